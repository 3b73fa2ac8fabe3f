// One enumerator style and one toString (issue 15.4): every enum's MCID_ENUM_NAMES table round-
// trips (toString then enumFromString gives the enumerator back), its names are unique, an
// unknown name is std::nullopt and a value outside the table prints "?"; all of it constexpr.
// That every enum has a complete table is checked by tests/architecture/check_enums.py.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "mcid/core/enum_names.hpp"

namespace mcid {
namespace {

enum class Colour { kRed, kDarkGreen, kBlue };
MCID_ENUM_NAMES(Colour,
                {Colour::kRed, "red"},
                {Colour::kDarkGreen, "dark_green"},
                {Colour::kBlue, "blue"});

TEST(EnumNames, RoundTripAndUnknowns) {
  for (Colour c : {Colour::kRed, Colour::kDarkGreen, Colour::kBlue}) {
    const auto back = enumFromString<Colour>(toString(c));
    ASSERT_TRUE(back.has_value()) << toString(c);
    EXPECT_EQ(*back, c);
  }
  EXPECT_EQ(toString(Colour::kDarkGreen), "dark_green");
  EXPECT_FALSE(enumFromString<Colour>("Red").has_value());  // names are exact
  EXPECT_FALSE(enumFromString<Colour>("").has_value());
  EXPECT_EQ(toString(static_cast<Colour>(7)), "?");
  EXPECT_EQ(enumNameList<Colour>(), "red, dark_green, blue");
  std::set<std::string_view> names;
  for (const auto& entry : mcidEnumNames(Colour{})) names.insert(entry.name);
  EXPECT_EQ(names.size(), 3u);
}

TEST(EnumNames, Constexpr) {
  static_assert(toString(Colour::kBlue) == "blue");
  static_assert(enumFromString<Colour>("red") == Colour::kRed);
  SUCCEED();
}

}  // namespace
}  // namespace mcid
