// A property over random worlds that holds only because every world came out
// infeasible proves nothing. RC_SOLVED_PROP(Suite, Name) { ...; return solved; }
// is RC_GTEST_PROP(Suite, Name, ()) whose body says whether its case was
// solved; after rapidcheck's cases the test also fails when fewer than a
// tenth of them were.
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <functional>
#include <string>

namespace itplan::test {

inline void check_solved_share(const std::string& name, const std::function<bool()>& property) {
  int cases = 0, solved = 0;
  const bool held = rc::check(name, [&] {
    const bool ok = property();  // a failing RC_ASSERT throws out of here, and is not counted
    ++cases;
    solved += ok;
  });
  EXPECT_TRUE(held) << name;
  // Shrinking reruns failing cases; when the property held, cases are rapidcheck's own.
  EXPECT_GE(10 * solved, cases) << name << ": " << solved << " of " << cases << " random worlds were solved";
}

}  // namespace itplan::test

#define RC_SOLVED_PROP(Suite, Name)                                                                   \
  bool Suite##_##Name##_case();                                                                       \
  TEST(Suite, Name) { ::itplan::test::check_solved_share(#Suite "." #Name, &Suite##_##Name##_case); } \
  bool Suite##_##Name##_case()
