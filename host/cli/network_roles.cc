#include "host/cli/network_roles.h"

#include "host/episode/episodes.h"

namespace codi {

std::vector<Role> ControllerRoles(const Network& net) {
  std::vector<Role> roles(net.neurons.size());
  std::vector<int> inputs, outputs;
  for (std::size_t k = 0; k < net.neurons.size(); ++k) {
    const int cell = net.neurons[k].cell;
    Role& r = roles[k];
    for (int slot = 0; slot < 4; ++slot) {
      for (int c : RegionCells(slot, 3)) {
        if (c == cell) r.sensor = kInputSensors[static_cast<std::size_t>(slot)];
      }
    }
    if (r.sensor >= 0) {
      r.name = "input";
      inputs.push_back(net.neurons[k].id);
    } else if (cell == LeftOutput() || cell == RightOutput()) {
      r.name = "output";
      r.motor = cell == LeftOutput() ? "left" : "right";
      outputs.push_back(net.neurons[k].id);
    }
  }
  const std::vector<bool> on = OnPaths(net, inputs, outputs);
  for (std::size_t k = 0; k < roles.size(); ++k) {
    if (roles[k].name == "neuron") roles[k].name = on[k] ? "hidden" : "dummy";
  }
  return roles;
}

std::string RoleLabel(int id, const Role& r) {
  std::string s = "n" + std::to_string(id) + " " + r.name;
  if (r.sensor >= 0) s += " s" + std::to_string(r.sensor);
  if (!r.motor.empty()) s += " " + r.motor;
  return s;
}

}  // namespace codi
