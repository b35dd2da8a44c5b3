// network_roles.h: the seed paper's roles (Fig. 3) of a 5x5x5 controller's neurons: input (a
// neuron in a sensor's input region, spec section 8), output (a wheel's neuron), hidden (on a
// path of links from an input to an output) or dummy (on none).
#ifndef CODI_HOST_NETWORK_ROLES_H_
#define CODI_HOST_NETWORK_ROLES_H_

#include <string>
#include <vector>

#include "analysis/network.h"

namespace codi {

struct Role {
  std::string name = "neuron";  // input, output, hidden, dummy; neuron when not a controller
  int sensor = -1;              // inputs: the Khepera sensor
  std::string motor;            // outputs: left or right
};

// One role per neuron of a controller's network (kControllerSize).
std::vector<Role> ControllerRoles(const Network& net);

// "n3 input s2", "n10 output right", "n8 dummy", ...
std::string RoleLabel(int id, const Role& role);

}  // namespace codi

#endif  // CODI_HOST_NETWORK_ROLES_H_
