#pragma once
// The bytes of a message between ranks: plain values copied as they are in memory, and
// length-prefixed texts. Copying memory is exact (a double arrives bit for bit) and is safe
// because every rank runs the same build on the same kind of machine (dist/build_identity.h).
// Structs go through pod() only if trivially copyable: a field added to one later travels
// with it, and one that cannot be copied (a string, a vector) stops the build here instead
// of arriving broken.
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace evo::dist {

class WireWriter {
 public:
  template <class T>
  WireWriter& pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>, "only plain data travels as bytes");
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  WireWriter& text(const std::string& s) {
    pod(uint64_t(s.size()));
    bytes_ += s;
    return *this;
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class WireReader {
 public:
  explicit WireReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>, "only plain data travels as bytes");
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const uint64_t n = pod<uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, size_t(n));
    at_ += size_t(n);
    return s;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("message is shorter than its contents say");
  }
  const std::string& bytes_;
  size_t at_ = 0;
};

}  // namespace evo::dist
