#include <itplan/core/Numbers.hpp>

#include <gtest/gtest.h>

#include <clocale>
#include <cstdio>
#include <string>

namespace itplan::test {
namespace {

using core::number_text;
using core::parse_number;

TEST(Numbers, TheWholeTextMustBeOneFiniteNumber) {
  EXPECT_EQ(parse_number("0.05"), 0.05);
  EXPECT_EQ(parse_number("-3"), -3.0);
  EXPECT_EQ(parse_number("+2.5e-3"), 2.5e-3);
  EXPECT_EQ(parse_number("1E3"), 1000.0);
  for (const char* bad :
       {"", "+", "-", "+-1", "++1", " 1", "1 ", "1,5", "0x10", "1e999", "inf", "-inf", "nan", "1.2.3", "5m", "e3"})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

TEST(Numbers, TextIsPrintfsGInTheCLocale) {
  char expected[64];
  for (const double v : {0.0, 0.196, 1e-7, 123456789.0, -2.5, 1.0 / 3.0, 6.02e23})
    for (const int digits : {6, 10, 15}) {
      std::snprintf(expected, sizeof expected, "%.*g", digits, v);
      EXPECT_EQ(number_text(v, digits), expected) << v << " " << digits;
    }
  EXPECT_EQ(number_text(0.65), "0.65");
  for (const double v : {0.0, -0.0, 0.005, 0.015, 2.675, -12.5, 1e15, 123.456})
    for (const int decimals : {0, 2, 6}) {
      std::snprintf(expected, sizeof expected, "%.*f", decimals, v);
      EXPECT_EQ(core::fixed_text(v, decimals), expected) << v << " " << decimals;
    }
  EXPECT_EQ(core::fixed_text(1.7976931348623157e308, 2).size(), 312u);
}

TEST(Numbers, ExactTextReadsBackAsTheSameDouble) {
  EXPECT_EQ(core::exact_text(0.1), "0.1");
  EXPECT_EQ(core::exact_text(-2.5), "-2.5");
  EXPECT_EQ(core::exact_text(1e300), "1e+300");
  for (const double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -4.9e-324, 1.7976931348623157e308})
    EXPECT_EQ(parse_number(core::exact_text(v)), v) << core::exact_text(v);
}

TEST(Numbers, TheProcesssLocaleChangesNothing) {
  // A locale whose decimal mark is a comma, where one is installed.
  const char* chosen = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "ru_RU.UTF-8"})
    if (std::setlocale(LC_NUMERIC, name)) {
      chosen = name;
      break;
    }
  if (!chosen) GTEST_SKIP() << "no locale with a decimal comma is installed";
  const auto v = parse_number("0.05");
  const std::string text = number_text(0.196);
  const std::string fixed = core::fixed_text(12.5, 2);
  std::setlocale(LC_NUMERIC, "C");
  EXPECT_EQ(v, 0.05) << chosen;
  EXPECT_EQ(text, "0.196") << chosen;
  EXPECT_EQ(fixed, "12.50") << chosen;
}

}  // namespace
}  // namespace itplan::test
