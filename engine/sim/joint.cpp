#include "sim/joint.h"

#include "core/quoted_list.h"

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
  return quoted_list(kJointKinds, [](const JointKind& k) { return k.name; });
}

}  // namespace evo
