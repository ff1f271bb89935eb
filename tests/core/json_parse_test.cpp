#include "core/json_parse.h"

#include <string>

#include <gtest/gtest.h>

#include "core/error.h"

namespace evo {
namespace {

TEST(JsonParse, KeepsKeysInFileOrder) {
  const JsonParseResult r = parse_json_guarded(R"({"b": 1, "a": [true, null, "x"], "c": {"d": 2.5}})");
  ASSERT_TRUE(r.ok) << r.problem;
  EXPECT_EQ(r.value.dump(), R"({"b":1,"a":[true,null,"x"],"c":{"d":2.5}})");
  EXPECT_EQ(r.value.begin().key(), "b");
}

TEST(JsonParse, SyntaxErrorsGiveLineColumnAndField) {
  const JsonParseResult r = parse_json_guarded("{\"a\": {\"b\": [1,\n 2,,]}}");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.field, "a.b[2]");
  EXPECT_EQ(r.problem.rfind("syntax error at line 2, column 4: ", 0), 0u) << r.problem;
  EXPECT_EQ(r.problem.find('\n'), std::string::npos) << r.problem;
  const JsonParseResult unfinished = parse_json_guarded("{\"a\": 1");
  EXPECT_FALSE(unfinished.ok);
  EXPECT_EQ(unfinished.problem.rfind("syntax error at line 1, column ", 0), 0u) << unfinished.problem;
}

TEST(JsonParse, DuplicateKeysAreRefused) {
  const JsonParseResult r = parse_json_guarded(R"({"x": {"y": 1, "y": 2}})");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.field, "x.y");
  EXPECT_EQ(r.problem, "duplicate field");
}

TEST(JsonParse, NestingStopsAtTheLimit) {
  const std::string at_limit = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(parse_json_guarded(at_limit).ok);
  const JsonParseResult deeper = parse_json_guarded("[" + at_limit + "]");
  EXPECT_FALSE(deeper.ok);
  EXPECT_EQ(deeper.problem, "nested deeper than 32 levels");
  EXPECT_FALSE(parse_json_guarded(std::string(1000000, '[')).ok);  // stops early, builds nothing deep
}

TEST(JsonParse, DocumentErrorsAreOneLineNamingTheFileAndField) {
  EXPECT_EQ(parse_json_document("[1, 2]", "f.json").size(), 2u);
  try {
    parse_json_document("{\"a\": [1, x]}", "f.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.json: a[1]: syntax error at line 1, column 11: ", 0), 0u) << e.what();
  }
}

TEST(JsonParse, PrintableMakesOneShortLine) {
  EXPECT_EQ(printable("a\nb\x01\xff"), "a?b??");
  EXPECT_EQ(printable(std::string(10, 'x'), 4), "xxxx...");
}

}  // namespace
}  // namespace evo
