// JSON from outside refused before it can hurt (io/JsonText.hpp): too deep
// to echo, not UTF-8, a key twice; each refusal names its field.
#include <itplan/io/JsonText.hpp>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace itplan::io {
namespace {

JsonTextError refusal_of(const std::string& text, int depth = 8) {
  try {
    parse_json_text(text, depth);
  } catch (const JsonTextError& e) {
    return e;
  }
  ADD_FAILURE() << "taken: " << text.substr(0, 80);
  return {0, "?", "?"};
}

TEST(JsonText, DeepValuesAreRefusedAtTheirFieldBeforeAnythingRecurses) {
  const std::string deep = R"({"name": "x", "start": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const JsonTextError e = refusal_of(deep);
  EXPECT_EQ(e.field, "start");
  EXPECT_EQ(e.offset, std::string(R"({"name": "x", "start": )").size() + 7);  // the 8th bracket opens the 9th level
  EXPECT_EQ(refusal_of("[" + deep + "]").field, "[0].start");
  EXPECT_NO_THROW(parse_json_text(R"({"a": [[[[[[1]]]]]]})", 8));
  // Brackets inside strings are text.
  EXPECT_NO_THROW(parse_json_text(R"({"a": ")" + std::string(50, '[') + R"("})", 2));
}

TEST(JsonText, TextThatIsNotUtf8IsRefusedAtItsByteAndField) {
  const std::string body = R"([{"name": "ok"}, {"goal": [1, 2], "name": "b)" + std::string("\xe2\x82") + R"("}])";
  const JsonTextError e = refusal_of(body);
  EXPECT_EQ(e.field, "[1].name");
  EXPECT_EQ(e.offset, body.find('\xe2'));
  EXPECT_NE(std::string(e.what()).find("0xE2"), std::string::npos) << e.what();
  EXPECT_EQ(refusal_of("{\"a\": 1, \xff}").field, "");
}

TEST(JsonText, AKeyTwiceInOneObjectIsRefusedButNotInTwo) {
  EXPECT_EQ(refusal_of(R"({"start": [1, 2], "goal": [3, 4], "start": [5, 6]})").field, "start");
  EXPECT_EQ(refusal_of(R"({"na\u006de": "a", "name": "b"})").field, "name");  // the same key, escaped
  EXPECT_NO_THROW(parse_json_text(R"([{"name": "a"}, {"name": "b"}])", 8));
  EXPECT_NO_THROW(parse_json_text(R"({"a": {"x": 1}, "b": {"x": 2}})", 8));
}

TEST(JsonText, SyntaxErrorsAreLocatedAndTheirMessagesPrintable) {
  const JsonTextError e = refusal_of("{\"a\": tru}");
  EXPECT_EQ(e.field, "");
  EXPECT_GT(e.offset, 0u);
  for (const char c : std::string(e.what())) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << e.what();
}

TEST(JsonText, AnExcerptIsCutWholeAndValid) {
  const nlohmann::json long_text = std::string(500, 'x') + "\xc3\xa9";
  const std::string cut = json_excerpt(long_text, 100);
  EXPECT_EQ(cut.size(), 103u);
  EXPECT_TRUE(cut.ends_with("..."));
  EXPECT_EQ(json_excerpt(nlohmann::json::array({1, 2})), "[1,2]");
}

// Whatever the bytes, a refusal or a value: never a crash, and a refused
// text's offset lies within it.
RC_GTEST_PROP(JsonText, AnyBytesAreTakenOrRefusedWithinThemselves, ()) {
  const auto pieces = *rc::gen::container<std::vector<std::string>>(rc::gen::element<std::string>(
      "{", "}", "[", "]", "\"k\"", ":", ",", "1", "\"\xff\"", "\"a\\\"\"", " ", "\"\\u0000\"", "null"));
  std::string text;
  for (const auto& p : pieces) text += p;
  try {
    parse_json_text(text, 4);
  } catch (const JsonTextError& e) {
    RC_ASSERT(e.offset <= text.size());
  }
}

}  // namespace
}  // namespace itplan::io
