// A bus channel declared once: its default name, value type, unit and text in one constexpr
// descriptor. Ports, Bus::publish and Bus::input derive from it, so a producer and a reader of
// the same descriptor agree on the value type at compile time. Where a channel is wired by name
// at run time (a scenario's `ports:`, a CSV writer's `channels:`), ValueType compares type ids.
#pragma once

#include <array>
#include <string>
#include <typeindex>
#include <typeinfo>

#include "framework/math.hpp"

namespace tidesurf {

/// The printable name of a channel value type, for help, docs and messages; never compared.
template <class T>
struct ChannelType;
#define TIDESURF_CHANNEL_TYPE(T, NAME)                    \
  template <>                                             \
  struct ChannelType<T> {                                 \
    static const char* name() { return NAME; }            \
  }
TIDESURF_CHANNEL_TYPE(double, "Scalar");
TIDESURF_CHANNEL_TYPE(Vec3, "Vec3");
TIDESURF_CHANNEL_TYPE(Quat, "Quaternion");
TIDESURF_CHANNEL_TYPE(FacetField<double>, "FacetScalar");
TIDESURF_CHANNEL_TYPE(FacetField<Vec3>, "FacetVec3");

/// A channel's value type at run time: equal when the C++ types are, printed by name. The
/// default is "any" (a reader that takes every type, such as the CSV writer's "*").
class ValueType {
 public:
  ValueType() = default;
  template <class T>
  static ValueType of() {
    return ValueType(typeid(T), ChannelType<T>::name());
  }
  bool any() const { return id_ == typeid(void); }
  const char* name() const { return name_; }
  template <class T>
  bool is() const {
    return id_ == typeid(T);
  }
  bool operator==(const ValueType& other) const { return id_ == other.id_; }
  bool operator!=(const ValueType& other) const { return id_ != other.id_; }

 private:
  ValueType(const std::type_info& id, const char* name) : id_(id), name_(name) {}
  std::type_index id_ = typeid(void);
  const char* name_ = "*";
};

/// The descriptor. One per channel, in the contract header of the family that produces it
/// (components/<family>/<family>_channels.hpp) or, when a family that may not include the
/// producer reads it, in components/channels/shared_channels.hpp.
template <class T>
struct Channel {
  using value_type = T;
  const char* name;                      ///< default channel name; `ports:` may rebind it
  const char* unit;                      ///< SI unit of the value ("m", "rad/s", "1", "-")
  const char* text;                      ///< what the value is, for help and the reference
  std::array<const char*, 4> columns{};  ///< CSV column names of its components; unused: nullptr
};

/// A descriptor bound to the channel name a scenario gave it (Component::channel applies the
/// `ports:` rebinding); the type travels with it into Bus::publish and Bus::input.
template <class T>
struct ChannelRef {
  explicit ChannelRef(const Channel<T>& c) : name(c.name) {}
  ChannelRef(const Channel<T>&, std::string bound) : name(std::move(bound)) {}
  std::string name;
};

}  // namespace tidesurf
