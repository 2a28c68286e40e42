// The time bus: named, typed channels, each with exactly one producer. Components publish
// signals and hold Input handles; they never call each other.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "framework/channel.hpp"
#include "framework/errors.hpp"
#include "framework/signal.hpp"

namespace tidesurf {

/// A channel's slot on the bus: its bound name, value type and producer, and the signal once
/// published.
struct BusChannel {
  std::string name;
  ValueType type;
  std::string producer;             ///< component instance name
  std::vector<std::string> columns; ///< CSV column names for its components (x_m, y_m, z_m)
  std::string origin;               ///< where the producer's data come from (a file), for messages
  std::shared_ptr<SignalBase> signal;
};

/// A consumer's handle on a channel; reads check the produced span.
template <class T>
class Input {
 public:
  Input() = default;
  Input(const BusChannel* channel, std::string reader) : channel_(channel), reader_(std::move(reader)) {}
  bool linked() const { return channel_ != nullptr && channel_->signal != nullptr; }
  const BusChannel& channel() const { return *channel_; }

  T at(double t) const {
    const Signal<T>& s = signal();
    Span span = s.span();
    double tol = 1e-9 * std::max(1.0, std::fabs(t));
    if (!span.contains(t, tol)) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "channel '" << channel_->name << "' read by '" << reader_ << "' at t = " << t
          << " s, outside what '" << channel_->producer << "'"
          << (channel_->origin.empty() ? "" : " (" + channel_->origin + ")") << " has produced";
      if (span.to < span.from) msg << " (nothing yet)";
      else msg << " ([" << span.from << ", " << span.to << "] s)";
      throw RunError(msg.str());
    }
    return s.at(t);
  }
  /// For static (ConstantSignal) channels: the value, whatever the time.
  T value() const { return signal().at(0.0); }

 private:
  const Signal<T>& signal() const {
    if (!linked()) throw RunError("internal: input read by '" + reader_ + "' is not linked to a producer");
    auto* s = dynamic_cast<const Signal<T>*>(channel_->signal.get());
    if (!s)
      throw RunError("internal: channel '" + channel_->name + "' holds " + channel_->type.name() + ", read as " +
                     ChannelType<T>::name());
    return *s;
  }
  const BusChannel* channel_ = nullptr;
  std::string reader_;
};

class Bus {
  // Keeps publish's signal argument out of template deduction: T comes from the descriptor.
  template <class T>
  struct Same {
    using type = T;
  };

 public:
  /// Called by the graph before any component connects: one slot per bound channel.
  void declare(const std::string& name, ValueType type, const std::string& producer,
               std::vector<std::string> columns = {});
  bool has(const std::string& name) const { return channels_.count(name) > 0; }
  const BusChannel& channel(const std::string& name) const;
  std::vector<std::string> names() const;

  /// Say where a channel's data come from (e.g. a table file), for read-outside-span messages.
  void set_origin(const std::string& name, const std::string& origin) { slot(name).origin = origin; }

  /// Publish on a descriptor's channel: the signal's value type is the descriptor's (a Signal of
  /// another type does not compile). The slot was declared from the same descriptor's port.
  template <class T>
  void publish(const ChannelRef<T>& ref, const std::string& producer,
               std::shared_ptr<Signal<typename Same<T>::type>> signal) {
    BusChannel& c = slot(ref.name);
    if (c.producer != producer)
      throw RunError("internal: '" + producer + "' publishes '" + ref.name + "', bound to '" + c.producer + "'");
    if (c.type != ValueType::of<T>())
      throw RunError("internal: '" + producer + "' publishes '" + ref.name + "' as " + ChannelType<T>::name() +
                     " but its port declares " + c.type.name());
    c.signal = std::move(signal);
  }

  /// A reader's handle on a descriptor's channel, typed by the descriptor; it resolves when the
  /// producer publishes (producers connect first). Unbound (an optional input): not linked.
  template <class T>
  Input<T> input(const ChannelRef<T>& ref, const std::string& reader) const {
    return input<T>(ref.name, reader);
  }

  /// The same for a channel named at run time (a CSV writer's `channels:`): T must be the type
  /// the channel was declared with.
  template <class T>
  Input<T> input(const std::string& name, const std::string& reader) const {
    auto it = channels_.find(name);
    if (it == channels_.end()) return Input<T>();
    if (it->second.type != ValueType::of<T>())
      throw RunError("internal: '" + reader + "' reads '" + name + "' as " + ChannelType<T>::name() +
                     " but '" + it->second.producer + "' produces " + it->second.type.name());
    return Input<T>(&it->second, reader);
  }

 private:
  BusChannel& slot(const std::string& name);
  std::map<std::string, BusChannel> channels_;
};

}  // namespace tidesurf
