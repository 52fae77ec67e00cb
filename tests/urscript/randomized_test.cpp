// Seeded randomized checks of the URScript interpreter against a reference computed here:
// arithmetic expressions (URScript's int/float rules: 32-bit wrapping ints, float division) and
// sleep durations in controller cycles.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/random.h"
#include "urscript/fake_machine.h"

namespace teletwin::urscript {
namespace {

constexpr uint64_t kRandomSeed = 20261217;  // fixed: the cases are the same in every run
constexpr int kExpressions = 300;
constexpr int kSleeps = 200;
constexpr int kMaxDepth = 4;          // of a generated expression
constexpr int kMaxRandomCycles = 1000;

struct Expr {
  std::string text;
  bool is_int = true;
  int32_t i = 0;
  double f = 0.0;
  double Number() const { return is_int ? static_cast<double>(i) : f; }
};

int32_t Wrap(int64_t x) { return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(x))); }

Expr Leaf(Rng& rng) {
  Expr e;
  if (rng.Uniform() < 0.6) {
    e.i = static_cast<int32_t>(std::floor(rng.Uniform(-50.0, 51.0)));
    char buf[32];
    std::snprintf(buf, sizeof(buf), e.i < 0 ? "(%d)" : "%d", e.i);
    e.text = buf;
  } else {
    // quarters are exact in binary and in decimal text
    e.is_int = false;
    e.f = std::floor(rng.Uniform(-200.0, 201.0)) / 4.0;
    char buf[32];
    std::snprintf(buf, sizeof(buf), e.f < 0 ? "(%.2f)" : "%.2f", e.f);
    e.text = buf;
  }
  return e;
}

// the reference: what the interpreter must compute, in the same order of operations
Expr Generate(Rng& rng, int depth) {
  if (depth >= kMaxDepth || rng.Uniform() < 0.3) return Leaf(rng);
  const Expr a = Generate(rng, depth + 1);
  const Expr b = Generate(rng, depth + 1);
  const char* ops = "+-*/";
  char op = ops[static_cast<int>(rng.Uniform(0.0, 4.0))];
  if (op == '/' && b.Number() == 0.0) op = '+';
  Expr e;
  e.text = "(" + a.text + " " + op + " " + b.text + ")";
  if (a.is_int && b.is_int && op != '/') {
    const int64_t x = a.i, y = b.i;
    e.i = Wrap(op == '+' ? x + y : op == '-' ? x - y : x * y);
  } else {
    e.is_int = false;
    const double x = a.Number(), y = b.Number();
    e.f = op == '+' ? x + y : op == '-' ? x - y : op == '*' ? x * y : x / y;
  }
  return e;
}

TEST(UrscriptRandomized, ArithmeticMatchesTheReference) {
  Rng rng(kRandomSeed, "urscript_expressions");
  int ints = 0, floats = 0;
  for (int k = 0; k < kExpressions; ++k) {
    const Expr e = Generate(rng, 0);
    FakeMachine m;
    Interpreter in(m, 0.008);
    const std::string src = std::string(e.is_int ? "write_output_integer_register" : "write_output_float_register") +
                            "(0, " + e.text + ")\ntextmsg(" + e.text + ")\n";
    ASSERT_TRUE(in.Start(src, 0.0)) << src << in.ErrorText();
    double now_s = 0.0;
    RunCycles(in, m, kMaxRandomCycles, &now_s);
    ASSERT_EQ(in.RunStatus(), Status::kFinished) << src << in.ErrorText();
    if (e.is_int) {
      EXPECT_EQ(m.out_int[0], e.i) << e.text;
      ++ints;
    } else {
      // the same IEEE operations in the same order: bit-identical
      EXPECT_EQ(m.out_double[0], e.f) << e.text;
      ++floats;
    }
    ASSERT_EQ(m.messages.size(), 1u);
    EXPECT_EQ(m.messages[0], FormatValue(e.is_int ? Value::Int(e.i) : Value::Float(e.f))) << e.text;
  }
  // both kinds of result were drawn
  EXPECT_GT(ints, kExpressions / 10);
  EXPECT_GT(floats, kExpressions / 10);
}

TEST(UrscriptRandomized, SleepLastsWholeCyclesRoundedUp) {
  Rng rng(kRandomSeed, "urscript_sleeps");
  for (int k = 0; k < kSleeps; ++k) {
    const double period_s = rng.Uniform() < 0.5 ? 0.002 : 0.008;
    // a whole number of microseconds, so the text is the value
    const double sleep_s = std::floor(rng.Uniform(1.0, 100000.0)) * 1e-6;
    char text[32];
    std::snprintf(text, sizeof(text), "%.6f", sleep_s);
    FakeMachine m;
    Interpreter in(m, period_s);
    ASSERT_TRUE(in.Start(std::string("sleep(") + text + ")\n", 0.0));
    double now_s = 0.0;
    const int cycles = RunCycles(in, m, kMaxRandomCycles, &now_s);
    ASSERT_EQ(in.RunStatus(), Status::kFinished);
    // the sleep starts in cycle 1 and the program ends in the cycle it wakes in
    const int expected = 1 + std::max(1, static_cast<int>(std::ceil(sleep_s / period_s - 1e-9)));
    EXPECT_EQ(cycles, expected) << text << " s at " << period_s << " s";
  }
}

}  // namespace
}  // namespace teletwin::urscript
