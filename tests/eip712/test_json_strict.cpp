// The strict JSON reader for outside documents: duplicate keys, bounds, out-of-range numbers, and errors
// that never quote the input.
#include <gtest/gtest.h>

#include "han/eip712/json_strict.h"

using han::eip712::JsonLimits;
using han::eip712::parse_json_strict;

namespace {

void expect_json_error(std::string_view text, const std::string& code, const std::string& field,
                  const JsonLimits& limits = {}) {
  auto r = parse_json_strict(text, limits);
  const std::string head(text.substr(0, 40));
  ASSERT_FALSE(r.ok()) << head;
  EXPECT_EQ(r.error().code, code) << head;
  EXPECT_EQ(r.error().field, field) << head;
}

TEST(JsonStrict, ParsesWhatJsonParseParses) {
  const std::string text = R"({"a":[1,-2,3.5,"x",true,false,null,{"b":{}}],"c":18446744073709551615})";
  auto r = parse_json_strict(text);
  ASSERT_TRUE(r.ok()) << r.error().code;
  EXPECT_EQ(*r, nlohmann::json::parse(text));
  EXPECT_TRUE(parse_json_strict("7").ok());
  EXPECT_TRUE(parse_json_strict("[]").ok());
}

TEST(JsonStrict, RefusesDuplicateKeysNamingThePath) {
  expect_json_error(R"({"a":1,"a":2})", "json_duplicate_key", "a");
  expect_json_error(R"({"m":{"x":[0,{"k":1,"k":1}]}})", "json_duplicate_key", "m.x[1].k");
  EXPECT_TRUE(parse_json_strict(R"({"a":{"k":1},"b":{"k":1}})").ok());  // the same key in two objects is fine
}

TEST(JsonStrict, RefusesOutOfRangeNumbersAndMalformedInput) {
  expect_json_error("[1e999]", "invalid_json", "byte 6");
  expect_json_error(R"({"a":1,})", "invalid_json", "byte 8");
  expect_json_error("", "invalid_json", "byte 1");
  expect_json_error("[1] x", "invalid_json", "byte 5");
  auto tiny = parse_json_strict("[1e-400]");  // underflow is 0, as in JavaScript and strtod
  ASSERT_TRUE(tiny.ok());
  EXPECT_EQ((*tiny)[0].get<double>(), 0.0);
}

TEST(JsonStrict, ErrorsNeverQuoteTheInput) {
  for (std::string text : {"hunter2-secret-password\n", "{\"a\":hunter2}", "[1e999hunter2]", "{\"hunter2\":1,\"hunter2\":2"}) {
    auto r = parse_json_strict(text);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().detail.find("hunter"), std::string::npos) << r.error().detail;
    if (r.error().code != "json_duplicate_key") {
      EXPECT_EQ(r.error().field.find("hunter"), std::string::npos);
    }
  }
}

TEST(JsonStrict, BoundsSizeDepthAndValueCount) {
  JsonLimits small;
  small.max_bytes = 10;
  expect_json_error("[1,2,3,4,5,6]", "json_too_large", "", small);
  EXPECT_TRUE(parse_json_strict("[1,2,3,4]", small).ok());
  expect_json_error(std::string(65, '[') + std::string(65, ']'), "json_too_deep", "");
  EXPECT_TRUE(parse_json_strict(std::string(64, '[') + std::string(64, ']')).ok());
  JsonLimits few;
  few.max_values = 4;
  expect_json_error("[1,2,3,4]", "json_too_many_values", "", few);
  EXPECT_TRUE(parse_json_strict("[1,2,3]", few).ok());
  // A megabyte of nesting is refused at the depth bound, without recursion; more than 1 MiB by its size.
  expect_json_error(std::string(500000, '[') + std::string(500000, ']'), "json_too_deep", "");
  expect_json_error(std::string(600000, '[') + std::string(600000, ']'), "json_too_large", "");
}

}  // namespace
