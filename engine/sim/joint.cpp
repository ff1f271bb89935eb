#include "sim/joint.h"

#include <iterator>

namespace evo {

bool parse_joint_type(const std::string& name, JointType* type) {
  for (const JointKind& k : kJointKinds)
    if (name == k.name) {
      *type = k.type;
      return true;
    }
  return false;
}

std::string joint_type_choices() {
  std::string out;
  const size_t n = std::size(kJointKinds);
  for (size_t i = 0; i < n; ++i)
    out += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string("\"") + kJointKinds[i].name + "\"";
  return out;
}

}  // namespace evo
