#pragma once
// Shared by the brain tests: the darter (tests/assets.h) on its follow settings and the bundled
// path presets.
#include <string>

#include "assets.h"
#include "brain/follow.h"
#include "brain/path.h"

namespace evo::test {

inline FollowParams darter_params() {
  FollowParams p;
  p.sim = darter_sim();
  return p;
}

inline Path preset(const std::string& name) { return load_path(asset("paths/" + name + ".path.json")); }

}  // namespace evo::test
