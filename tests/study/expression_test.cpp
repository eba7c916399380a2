// The derived-key expressions: precedence, functions, and errors that name the key.

#include <gtest/gtest.h>

#include <cmath>

#include "engine/error.hpp"
#include "study/expression.hpp"

namespace moonpool::study {
namespace {

double eval(const std::string& text, const std::map<std::string, double>& v = {}) {
  return Expression(text, "derived.x.value").evaluate(v);
}

std::string error(const std::string& text, const std::map<std::string, double>& v = {}) {
  try {
    Expression(text, "derived.x.value").evaluate(v);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Expression, PrecedenceAndAssociativity) {
  EXPECT_EQ(eval("1 + 2 * 3"), 7.0);
  EXPECT_EQ(eval("(1 + 2) * 3"), 9.0);
  EXPECT_EQ(eval("2 ^ 3 ^ 2"), 512.0);  // right-associative
  EXPECT_EQ(eval("-2 ^ 2"), -4.0);      // the power binds tighter than the sign
  EXPECT_EQ(eval("10 - 4 - 3"), 3.0);   // left-associative
  EXPECT_EQ(eval("12 / 3 / 2"), 2.0);
  EXPECT_EQ(eval("1.5e2 + .5"), 150.5);
}

TEST(Expression, AxesAndFunctions) {
  const std::map<std::string, double> v = {{"start", 20.0}, {"speed", 0.25}, {"tp", 9.0}, {"heading_deg", 90.0}};
  // the winch stop time of the issue: start + 16 m / speed
  EXPECT_EQ(eval("start + 16 / speed", v), 84.0);
  EXPECT_EQ(eval("tp", v), 9.0);
  EXPECT_NEAR(eval("sin(rad(heading_deg))", v), 1.0, 1e-15);
  EXPECT_EQ(eval("max(tp, 2 * start) - min(1, speed)", v), 39.75);
  EXPECT_EQ(eval("sqrt(abs(-16))"), 4.0);
  EXPECT_NEAR(eval("log(exp(2))"), 2.0, 1e-15);
  const Expression e("start + 16 / speed + start", "k");
  EXPECT_EQ(e.variables(), (std::vector<std::string>{"start", "speed"}));
}

TEST(Expression, ErrorsNameTheKeyAndTheProblem) {
  EXPECT_NE(error("1 +").find("derived.x.value: expression ends early"), std::string::npos) << error("1 +");
  EXPECT_NE(error("(1 + 2").find("expected ')'"), std::string::npos);
  EXPECT_NE(error("2 $ 3").find("unexpected '$' at column 3"), std::string::npos) << error("2 $ 3");
  EXPECT_NE(error("system(1)").find("unknown function 'system'"), std::string::npos);
  EXPECT_NE(error("max(1)").find("max() takes 2 arguments"), std::string::npos);
  EXPECT_NE(error("hs * 2").find("derived.x.value: 'hs' is not a numeric axis"), std::string::npos);
  EXPECT_NE(error("1 / x", {{"x", 0.0}}).find("not a finite number"), std::string::npos);
  EXPECT_NE(error("sqrt(0 - 1)").find("not a finite number"), std::string::npos);
}

}  // namespace
}  // namespace moonpool::study
