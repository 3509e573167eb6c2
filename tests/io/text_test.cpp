#include "sinew/io/text.hpp"

#include <gtest/gtest.h>

namespace sinew::text {
namespace {

TEST(ParseNumber, AcceptsDecimalsAndExponents) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number("  -2e-3 "), -2e-3);
  EXPECT_EQ(parse_number("+4"), 4.0);
  EXPECT_EQ(parse_number("0"), 0.0);
}

TEST(ParseNumber, RejectsEverythingElse) {
  for (const char* s : {"", " ", "abc", "1.5x", "nan", "NaN", "inf", "-inf", "infinity", "1e999",
                        "1,5", "++1", "+-1", "0x10", "1 2"}) {
    EXPECT_FALSE(parse_number(s).has_value()) << s;
  }
}

TEST(ParseVec3, SpacesOrCommas) {
  EXPECT_EQ(parse_vec3("1 2 3"), Vec3(1, 2, 3));
  EXPECT_EQ(parse_vec3("1,2,3"), Vec3(1, 2, 3));
  EXPECT_EQ(parse_vec3(" 1 , -2,\t3e1 "), Vec3(1, -2, 30));
}

TEST(ParseVec3, RejectsWrongSizesAndNonFinite) {
  for (const char* s : {"", "1 2", "1 2 3 4", "1,,2,3", "1 2 3,", ",1 2 3", "1 nan 3", "1 inf 3",
                        "1 2 x", "123"}) {
    EXPECT_FALSE(parse_vec3(s).has_value()) << s;
  }
}

TEST(ParseNumbers, FourForAnAxisAngle) {
  double v[4];
  ASSERT_TRUE(parse_numbers("0,1,0,90", v));
  EXPECT_EQ(v[3], 90.0);
  EXPECT_FALSE(parse_numbers("0,1,0", v));
}

TEST(Join, ListsForMessages) {
  EXPECT_EQ(join({}), "");
  EXPECT_EQ(join({"a"}), "a");
  EXPECT_EQ(join({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(join({"x", "y"}, " | "), "x | y");
}

}  // namespace
}  // namespace sinew::text
