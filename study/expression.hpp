#pragma once
// A small, safe arithmetic language for a study's derived keys: numbers, variable names (the
// study's axes), + - * / ^ (power, right-associative), unary minus, parentheses and the
// functions sqrt, abs, exp, log, sin, cos, tan (radians), min, max, deg, rad. Nothing else: no
// assignment, no loops, no access to anything but the given variables.

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace moonpool::study {

class Expression {
 public:
  // Parse text; throws Error "<where>: <problem> at column N" on a syntax error or an unknown
  // function. where names the key the expression was written at.
  Expression(const std::string& text, const std::string& where);
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;

  const std::string& text() const { return text_; }
  // the variable names it reads, in order of first use
  const std::vector<std::string>& variables() const { return variables_; }
  // Evaluate; throws Error naming where and the variable when one is missing, or when the result
  // is not a finite number (division by zero, sqrt of a negative number...).
  double evaluate(const std::map<std::string, double>& values) const;

  struct Term;

 private:
  std::string text_, where_;
  std::unique_ptr<Term> root_;
  std::vector<std::string> variables_;
};

}  // namespace moonpool::study
