#include "framework/bus.hpp"

namespace tidesurf {

void Bus::declare(const std::string& name, ValueType type, const std::string& producer,
                  std::vector<std::string> columns) {
  if (channels_.count(name)) throw RunError("internal: channel '" + name + "' declared twice");
  BusChannel c;
  c.name = name;
  c.type = type;
  c.producer = producer;
  c.columns = std::move(columns);
  channels_.emplace(name, std::move(c));
}

const BusChannel& Bus::channel(const std::string& name) const {
  auto it = channels_.find(name);
  if (it == channels_.end()) throw RunError("internal: no channel '" + name + "' on the bus");
  return it->second;
}

BusChannel& Bus::slot(const std::string& name) {
  auto it = channels_.find(name);
  if (it == channels_.end()) throw RunError("internal: no channel '" + name + "' on the bus");
  return it->second;
}

std::vector<std::string> Bus::names() const {
  std::vector<std::string> out;
  for (const auto& [n, c] : channels_) out.push_back(n);
  return out;
}

}  // namespace tidesurf
