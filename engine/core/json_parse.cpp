#include "core/json_parse.h"

#include <vector>

#include "core/error.h"

namespace evo {

namespace {

using Json = nlohmann::ordered_json;

// Builds the document from nlohmann's SAX events (its parser is iterative, so the only
// recursion risk is the depth of what gets built, which this handler caps).
class GuardedBuilder {
 public:
  GuardedBuilder(const std::string& text, int max_depth) : text_(text), max_depth_(max_depth) {}

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool v) { return add(Json(v)); }
  bool number_integer(Json::number_integer_t v) { return add(Json(v)); }
  bool number_unsigned(Json::number_unsigned_t v) { return add(Json(v)); }
  bool number_float(Json::number_float_t v, const std::string&) { return add(Json(v)); }
  bool string(std::string& v) { return add(Json(std::move(v))); }
  bool binary(Json::binary_t& v) { return add(Json::binary(std::move(v))); }

  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(std::string& k) {
    Frame& f = stack_.back();
    if (f.node->contains(k)) {
      f.key = k;
      f.pending = true;
      return fail_here(0, "duplicate field");
    }
    f.key = std::move(k);
    f.pending = true;
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    return fail_here(position, reason(ex.what()));
  }

  JsonParseResult result() {
    JsonParseResult r;
    r.ok = error_.empty() && done_;
    r.problem = error_;
    r.field = error_field_;
    if (r.ok) r.value = std::move(root_);
    return r;
  }

 private:
  struct Frame {
    Json* node;
    std::string key;       // the current key, for objects
    bool pending = false;  // the key's value is being read (for the error's field name)
  };

  // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1,
  // column 5: syntax error while parsing value - invalid literal; last read: 'x'"; the
  // position is reported separately, so keep only the reason.
  static std::string reason(const std::string& what) {
    std::string s = what;
    if (const size_t b = s.find("] "); s.rfind("[json.exception", 0) == 0 && b != std::string::npos)
      s = s.substr(b + 2);
    if (s.rfind("parse error", 0) == 0)
      if (const size_t c = s.find(": "); c != std::string::npos) s = s.substr(c + 2);
    return printable(s, 120);
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : stack_) {
      const bool top = &f == &stack_.back();
      if (f.node->is_object()) {
        // Below the top, the key is the open child's; at the top, only while its value is
        // being read (between fields the object itself is the place).
        if (top && !f.pending) break;
        if (!p.empty()) p += '.';
        p += f.key;
      } else {
        // An open child container was already appended; a pending scalar was not.
        const size_t n = f.node->size();
        p += '[';
        p += std::to_string(top ? n : n - 1);
        p += ']';
      }
    }
    return p;
  }

  bool fail_here(std::size_t position, const std::string& problem) {
    if (!error_.empty()) return false;
    error_field_ = path();
    if (position > 0) {
      // position counts the characters read, the offending one included.
      const size_t at = std::min(position - 1, text_.size());
      size_t line = 1, line_start = 0;
      for (size_t i = 0; i < at; ++i)
        if (text_[i] == '\n') {
          ++line;
          line_start = i + 1;
        }
      error_ = "syntax error at line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1) +
               ": " + problem;
    } else {
      error_ = problem;
    }
    return false;
  }

  // Where the next value goes: the root, the end of an array, or the current key.
  Json* slot() {
    if (stack_.empty()) return &root_;
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      f.node->push_back(nullptr);
      return &f.node->back();
    }
    f.pending = false;
    return &(*f.node)[f.key];
  }

  bool add(Json&& v) {
    if (stack_.empty()) done_ = true;
    *slot() = std::move(v);
    return true;
  }

  bool open(Json&& container) {
    if (int(stack_.size()) >= max_depth_)
      return fail_here(0, "nested deeper than " + std::to_string(max_depth_) + " levels");
    if (stack_.empty()) done_ = true;
    Json* s = slot();
    *s = std::move(container);
    stack_.push_back({s, {}});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  const std::string& text_;
  int max_depth_;
  Json root_;
  std::vector<Frame> stack_;
  bool done_ = false;
  std::string error_, error_field_;
};

}  // namespace

std::string printable(const std::string& s, size_t max_chars) {
  std::string out;
  for (const char ch : s) {
    if (out.size() >= max_chars) {
      out += "...";
      break;
    }
    const unsigned char u = static_cast<unsigned char>(ch);
    out += (u < 0x20 || u >= 0x7f) ? '?' : ch;
  }
  return out;
}

JsonParseResult parse_json_guarded(const std::string& text, int max_depth) {
  GuardedBuilder builder(text, max_depth);
  Json::sax_parse(text, &builder, Json::input_format_t::json, /*strict=*/true);
  return builder.result();
}

nlohmann::ordered_json parse_json_document(const std::string& text, const std::string& source) {
  JsonParseResult parsed = parse_json_guarded(text);
  if (!parsed.ok) throw InputError(input_message(source, parsed.field, parsed.problem));
  return std::move(parsed.value);
}

}  // namespace evo
