#include "study/expression.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "engine/error.hpp"

namespace moonpool::study {

// A parsed expression as a tree: a number, a variable, an operator on operands, or a function.
struct Expression::Term {
  enum class Kind { Number, Variable, Negate, Add, Subtract, Multiply, Divide, Power, Call } kind;
  double number = 0.0;
  std::string name;  // variable or function
  std::vector<std::unique_ptr<Term>> args;
};

namespace {

using Term = Expression::Term;

struct Function {
  const char* name;
  int arity;
  double (*f)(double, double);
};

const Function kFunctions[] = {
    {"sqrt", 1, [](double a, double) { return std::sqrt(a); }},
    {"abs", 1, [](double a, double) { return std::abs(a); }},
    {"exp", 1, [](double a, double) { return std::exp(a); }},
    {"log", 1, [](double a, double) { return std::log(a); }},
    {"sin", 1, [](double a, double) { return std::sin(a); }},
    {"cos", 1, [](double a, double) { return std::cos(a); }},
    {"tan", 1, [](double a, double) { return std::tan(a); }},
    {"deg", 1, [](double a, double) { return a * 180.0 / M_PI; }},
    {"rad", 1, [](double a, double) { return a * M_PI / 180.0; }},
    {"min", 2, [](double a, double b) { return std::min(a, b); }},
    {"max", 2, [](double a, double b) { return std::max(a, b); }},
};

const Function* findFunction(const std::string& name) {
  for (const Function& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

// Recursive descent:  sum := product (('+'|'-') product)*
//                     product := unary (('*'|'/') unary)*
//                     unary := '-' unary | power      power := atom ('^' unary)?
//                     atom := number | name | name '(' sum (',' sum)* ')' | '(' sum ')'
class Parser {
 public:
  Parser(const std::string& text, const std::string& where, std::vector<std::string>& vars)
      : s_(text), where_(where), vars_(vars) {}

  std::unique_ptr<Term> parse() {
    auto t = sum();
    skip();
    if (i_ < s_.size()) fail("unexpected '" + std::string(1, s_[i_]) + "'");
    return t;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(where_ + ": " + what + " at column " + std::to_string(i_ + 1) + " of '" + s_ + "'");
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool accept(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  static std::unique_ptr<Term> node(Term::Kind k, std::unique_ptr<Term> a, std::unique_ptr<Term> b = nullptr) {
    auto t = std::make_unique<Term>();
    t->kind = k;
    t->args.push_back(std::move(a));
    if (b) t->args.push_back(std::move(b));
    return t;
  }
  std::unique_ptr<Term> sum() {
    auto t = product();
    for (;;) {
      if (accept('+')) t = node(Term::Kind::Add, std::move(t), product());
      else if (accept('-')) t = node(Term::Kind::Subtract, std::move(t), product());
      else return t;
    }
  }
  std::unique_ptr<Term> product() {
    auto t = unary();
    for (;;) {
      if (accept('*')) t = node(Term::Kind::Multiply, std::move(t), unary());
      else if (accept('/')) t = node(Term::Kind::Divide, std::move(t), unary());
      else return t;
    }
  }
  std::unique_ptr<Term> unary() {
    if (accept('-')) return node(Term::Kind::Negate, unary());
    if (accept('+')) return unary();
    return power();
  }
  std::unique_ptr<Term> power() {
    auto t = atom();
    if (accept('^')) t = node(Term::Kind::Power, std::move(t), unary());
    return t;
  }
  std::unique_ptr<Term> atom() {
    skip();
    if (i_ >= s_.size()) fail("expression ends early");
    if (accept('(')) {
      auto t = sum();
      if (!accept(')')) fail("expected ')'");
      return t;
    }
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      auto t = std::make_unique<Term>();
      t->kind = Term::Kind::Number;
      const auto r = std::from_chars(s_.data() + i_, s_.data() + s_.size(), t->number);
      if (r.ec != std::errc()) fail("malformed number");
      i_ = static_cast<std::size_t>(r.ptr - s_.data());
      return t;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const std::size_t start = i_;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
      auto t = std::make_unique<Term>();
      t->name = s_.substr(start, i_ - start);
      if (accept('(')) {
        const Function* f = findFunction(t->name);
        if (!f) {
          i_ = start;
          fail("unknown function '" + t->name + "'");
        }
        t->kind = Term::Kind::Call;
        do t->args.push_back(sum());
        while (accept(','));
        if (!accept(')')) fail("expected ')'");
        if (static_cast<int>(t->args.size()) != f->arity)
          fail(t->name + "() takes " + std::to_string(f->arity) + " argument" + (f->arity > 1 ? "s" : ""));
        return t;
      }
      t->kind = Term::Kind::Variable;
      if (std::find(vars_.begin(), vars_.end(), t->name) == vars_.end()) vars_.push_back(t->name);
      return t;
    }
    fail("unexpected '" + std::string(1, c) + "'");
  }

  const std::string& s_;
  const std::string& where_;
  std::vector<std::string>& vars_;
  std::size_t i_ = 0;
};

double eval(const Term& t, const std::map<std::string, double>& values, const std::string& where) {
  auto arg = [&](int k) { return eval(*t.args[static_cast<std::size_t>(k)], values, where); };
  switch (t.kind) {
    case Term::Kind::Number: return t.number;
    case Term::Kind::Variable: {
      const auto it = values.find(t.name);
      if (it == values.end()) {
        std::string known;
        for (const auto& [k, v] : values) known += (known.empty() ? "" : ", ") + k;
        throw Error(where + ": '" + t.name + "' is not a numeric axis or derived value of the study (known: " +
                    (known.empty() ? "none" : known) + ")");
      }
      return it->second;
    }
    case Term::Kind::Negate: return -arg(0);
    case Term::Kind::Add: return arg(0) + arg(1);
    case Term::Kind::Subtract: return arg(0) - arg(1);
    case Term::Kind::Multiply: return arg(0) * arg(1);
    case Term::Kind::Divide: return arg(0) / arg(1);
    case Term::Kind::Power: return std::pow(arg(0), arg(1));
    case Term::Kind::Call: return findFunction(t.name)->f(arg(0), t.args.size() > 1 ? arg(1) : 0.0);
  }
  return 0.0;
}

}  // namespace

Expression::Expression(const std::string& text, const std::string& where) : text_(text), where_(where) {
  root_ = Parser(text_, where_, variables_).parse();
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::evaluate(const std::map<std::string, double>& values) const {
  const double v = eval(*root_, values, where_);
  if (!std::isfinite(v)) throw Error(where_ + ": '" + text_ + "' is not a finite number for these values");
  return v;
}

}  // namespace moonpool::study
