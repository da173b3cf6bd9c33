// The JSON the engine writes by hand: strings escaped as RFC 8259 wants them, and valid UTF-8
// whatever bytes a case or a -var value brought (a summary.json must always parse).
#include "io/json_text.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace polydem {
namespace {

TEST(JsonText, EscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(json_string("a\"b\\c\nd\te\x01"), "\"a\\\"b\\\\c\\nd\\te\\u0001\"");
}

TEST(JsonText, KeepsWellFormedUtf8) {
  EXPECT_EQ(json_string("h\xc3\xa9ptagone \xe2\x82\xac \xf0\x9f\x99\x82"), "\"h\xc3\xa9ptagone \xe2\x82\xac \xf0\x9f\x99\x82\"");
}

TEST(JsonText, BytesThatAreNotUtf8BecomeTheReplacementCharacter) {
  EXPECT_EQ(json_string("a\xff" "b"), "\"a\\ufffdb\"");                        // never a lead byte
  EXPECT_EQ(json_string("\xc3"), "\"\\ufffd\"");                                // cut short
  EXPECT_EQ(json_string("\xc0\xaf"), "\"\\ufffd\\ufffd\"");                    // overlong '/'
  EXPECT_EQ(json_string("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");         // a surrogate
  EXPECT_EQ(json_string("\xf4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // above U+10FFFF
}

TEST(JsonText, NumbersWithoutAJsonFormAreNull) {
  EXPECT_EQ(json_number(INFINITY), "null");
  EXPECT_EQ(json_number(NAN), "null");
  EXPECT_EQ(json_number(0.1), "0.1");
}

}  // namespace
}  // namespace polydem
