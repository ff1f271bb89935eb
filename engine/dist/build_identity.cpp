#include "dist/build_identity.h"

#include <dlfcn.h>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>

#include <ode/ode.h>

#include "core/fnv.h"

namespace evo::dist {

namespace {

// The file of the shared object (or executable) that holds `address`.
std::string object_file(const void* address) {
  Dl_info info{};
  if (dladdr(address, &info) == 0 || !info.dli_fname || !*info.dli_fname) return "";
  return info.dli_fname;
}

std::string machine() {
  const uint16_t probe = 1;
  std::ostringstream s;
  s << (*reinterpret_cast<const unsigned char*>(&probe) == 1 ? "little" : "big") << "-endian, pointer " << sizeof(void*)
    << ", long double " << sizeof(long double) << ", double mantissa " << DBL_MANT_DIG << ", FLT_EVAL_METHOD "
    << FLT_EVAL_METHOD;
  return s.str();
}

}  // namespace

std::string file_hash(const std::string& path) {
  std::FILE* f = path.empty() ? nullptr : std::fopen(path.c_str(), "rb");
  if (!f) return "unreadable";
  uint64_t h = kFnvOffsetBasis;
  unsigned char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) fnv1a(h, buf, n);
  std::fclose(f);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h);
  return hex;
}

BuildIdentity this_build() {
  double (*cosine)(double) = &::cos;
  BuildIdentity id;
  id.fields = {
      {"machine", machine()},
      {"compiler", __VERSION__},
      {"executable", file_hash("/proc/self/exe")},
      {"ODE library", file_hash(object_file(reinterpret_cast<const void*>(&dWorldCreate)))},
      {"maths library", file_hash(object_file(reinterpret_cast<const void*>(cosine)))},
  };
  return id;
}

std::string BuildIdentity::encode() const {
  std::string out;
  for (const auto& [name, value] : fields) out += name + "=" + value + "\n";
  return out;
}

BuildIdentity BuildIdentity::decode(const std::string& text) {
  BuildIdentity id;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq != std::string::npos) id.fields.emplace_back(line.substr(0, eq), line.substr(eq + 1));
  }
  return id;
}

std::string identity_difference(const BuildIdentity& here, const BuildIdentity& there) {
  for (size_t i = 0; i < here.fields.size(); ++i) {
    const auto& [name, value] = here.fields[i];
    const std::string other =
        i < there.fields.size() && there.fields[i].first == name ? there.fields[i].second : "missing";
    if (value != other) return name + " " + value + " here, " + other + " there";
  }
  if (there.fields.size() != here.fields.size()) return "identity fields differ in number";
  return "";
}

}  // namespace evo::dist
