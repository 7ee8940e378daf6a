// Ball arithmetic (Arb) at a per-thread working precision, and the exact, outward-rounded
// conversion of a ball to an Interval.
#include "ball.hpp"
#include "attempt.hpp"

#include <mpfr.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "imsmc/reference/errors.hpp"

namespace imsmc::oracle::rigorous {
namespace {

thread_local slong g_precision = 192;

/// The exact rational value of a finite arf (m 2^e).
reference::Rational rational_of(const arf_t x) {
  fmpz_t man, exp;
  fmpz_init(man);
  fmpz_init(exp);
  arf_get_fmpz_2exp(man, exp, x);
  const std::unique_ptr<char, void (*)(void*)> text(fmpz_get_str(nullptr, 10, man), flint_free);
  const slong e = fmpz_get_si(exp);
  fmpz_clear(man);
  fmpz_clear(exp);
  const reference::BigInt m(text.get());
  if (e >= 0) return reference::Rational(m << static_cast<unsigned>(e));
  return reference::Rational(m, reference::BigInt(1) << static_cast<unsigned>(-e));
}

/// Decimal text of a finite arf with `digits` significant digits, rounded toward -inf (down)
/// or +inf (up): "d.ddd...e+XX", or "0" for zero.
std::string decimal_of(const arf_t x, int digits, bool up) {
  if (arf_is_zero(x)) return "0";
  mpfr_t m;
  mpfr_init2(m, std::max<mpfr_prec_t>(2, static_cast<mpfr_prec_t>(arf_bits(x))));
  arf_get_mpfr(m, x, MPFR_RNDN);  // exact: the precision holds every bit of x
  mpfr_exp_t e = 0;
  char* raw = mpfr_get_str(nullptr, &e, 10, static_cast<std::size_t>(digits), m, up ? MPFR_RNDU : MPFR_RNDD);
  std::string s(raw);
  mpfr_free_str(raw);
  mpfr_clear(m);
  std::string sign;
  if (s[0] == '-') {
    sign = "-";
    s.erase(0, 1);
  }
  char exponent[32];
  std::snprintf(exponent, sizeof exponent, "e%+03ld", static_cast<long>(e - 1));
  return sign + s.substr(0, 1) + "." + s.substr(1) + exponent;
}

}  // namespace

slong working_precision() noexcept { return g_precision; }

namespace {

// FLINT keeps per-thread caches (its fmpz block of mpz_t, Arb's constants, MPFR's caches) that
// only flint_cleanup frees: without it every worker thread of diff and check --rigorous leaks
// them when it ends (LeakSanitizer, asan-ubsan preset: 670 kB for four threads). Every rigorous
// evaluation opens a PrecisionScope, so the scope registers the cleanup of its thread.
struct FlintThreadCleanup {
  ~FlintThreadCleanup() { flint_cleanup(); }
};

void clean_flint_caches_at_thread_exit() noexcept {
  static thread_local FlintThreadCleanup cleanup;
  static_cast<void>(cleanup);
}

}  // namespace

PrecisionScope::PrecisionScope(slong bits) noexcept : previous_(g_precision) {
  clean_flint_caches_at_thread_exit();
  g_precision = bits;
}
PrecisionScope::~PrecisionScope() { g_precision = previous_; }

Ball operator+(const Ball& a, const Ball& b) {
  Ball r;
  arb_add(r.get(), a.get(), b.get(), g_precision);
  return r;
}
Ball operator-(const Ball& a, const Ball& b) {
  Ball r;
  arb_sub(r.get(), a.get(), b.get(), g_precision);
  return r;
}
Ball operator*(const Ball& a, const Ball& b) {
  Ball r;
  arb_mul(r.get(), a.get(), b.get(), g_precision);
  return r;
}
Ball operator/(const Ball& a, const Ball& b) {
  // A division is never exact in general: at ARF_PREC_EXACT it would not terminate.
  Ball r;
  arb_div(r.get(), a.get(), b.get(), g_precision == ARF_PREC_EXACT ? 4096 : g_precision);
  return r;
}
Ball operator-(const Ball& a) {
  Ball r;
  arb_neg(r.get(), a.get());
  return r;
}

Ball sqrt_pos(const Ball& a) {
  Ball r;
  arb_sqrtpos(r.get(), a.get(), g_precision == ARF_PREC_EXACT ? 4096 : g_precision);
  return r;
}

void sin_cos(const Ball& angle, Ball& s, Ball& c) {
  arb_sin_cos(s.get(), c.get(), angle.get(), g_precision == ARF_PREC_EXACT ? 4096 : g_precision);
}

Ball hull(const Ball& a, const Ball& b) {
  Ball r;
  arb_union(r.get(), a.get(), b.get(), g_precision == ARF_PREC_EXACT ? 4096 : g_precision);
  return r;
}

Sign sign_of(const Ball& a) {
  if (arb_is_zero(a.get())) return Sign::kZero;
  if (arb_is_positive(a.get())) return Sign::kPositive;
  if (arb_is_negative(a.get())) return Sign::kNegative;
  return Sign::kUnknown;
}

Decision decide(Sign s, bool tie_is_true) {
  switch (s) {
    case Sign::kPositive: return Decision::kTrue;
    case Sign::kNegative: return Decision::kFalse;
    case Sign::kZero: return tie_is_true ? Decision::kTrue : Decision::kFalse;
    case Sign::kUnknown: break;
  }
  return Decision::kUndecided;
}

bool narrow(const Ball& a, slong bits) {
  if (!arb_is_finite(a.get())) return false;
  arf_t width, bound;
  arf_init(width);
  arf_init(bound);
  arf_set_mag(width, arb_radref(a.get()));
  arf_mul_2exp_si(width, width, 1);
  arf_abs(bound, arb_midref(a.get()));
  if (arf_cmp_si(bound, 1) < 0) arf_one(bound);
  arf_mul_2exp_si(bound, bound, -bits);
  const bool ok = arf_cmp(width, bound) <= 0;
  arf_clear(width);
  arf_clear(bound);
  return ok;
}

Interval to_interval(const Ball& a, int digits) {
  if (!arb_is_finite(a.get())) throw std::logic_error("rigorous: a non-finite ball reached an output");
  arf_t r, lo, hi;
  arf_init(r);
  arf_init(lo);
  arf_init(hi);
  arf_set_mag(r, arb_radref(a.get()));
  arf_sub(lo, arb_midref(a.get()), r, ARF_PREC_EXACT, ARF_RND_DOWN);
  arf_add(hi, arb_midref(a.get()), r, ARF_PREC_EXACT, ARF_RND_UP);
  Interval out{rational_of(lo), rational_of(hi), decimal_of(lo, digits, false), decimal_of(hi, digits, true)};
  arf_clear(r);
  arf_clear(lo);
  arf_clear(hi);
  return out;
}

Json decision_json(Decision d) {
  switch (d) {
    case Decision::kTrue: return true;
    case Decision::kFalse: return false;
    case Decision::kUndecided: break;
  }
  return "undecided";
}

const EnclosedOutput& EnclosedStep::output(const std::string& name) const {
  for (const EnclosedOutput& o : outputs) {
    if (o.name == name) return o;
  }
  throw std::out_of_range("rigorous: no output " + name);
}

Decision EnclosedStep::decision(const std::string& name) const {
  for (const EnclosedDecision& d : decisions) {
    if (d.name == name) return d.value;
  }
  throw std::out_of_range("rigorous: no decision " + name);
}

Json EnclosedStep::to_json() const {
  Json out = Json::object();
  for (const EnclosedOutput& o : outputs) {
    Json values = Json::array();
    for (const Interval& v : o.values) values.push_back(Json{{"lo", v.lo_text}, {"hi", v.hi_text}});
    out[o.name] = o.vector ? values : values.at(0);
  }
  for (const EnclosedDecision& d : decisions) out[d.name] = decision_json(d.value);
  if (!region.empty()) out["region"] = region;
  out["precision_bits"] = precision_bits;
  return out;
}

bool acceptable(const Attempt& a, long width_bits) {
  for (const EnclosedDecision& d : a.decisions) {
    if (d.value == Decision::kUndecided) return false;
  }
  for (const BallOutput& o : a.outputs) {
    if (o.undecided_branch) continue;
    for (const Ball& v : o.values) {
      if (!narrow(v, width_bits)) return false;
    }
  }
  return true;
}

EnclosedStep finish(const Attempt& a, long bits, int digits) {
  EnclosedStep step;
  for (const BallOutput& o : a.outputs) {
    EnclosedOutput e{o.name, {}, o.vector, o.undecided_branch};
    for (const Ball& v : o.values) e.values.push_back(to_interval(v, digits));
    step.outputs.push_back(std::move(e));
  }
  step.decisions = a.decisions;
  step.region = a.region;
  step.precision_bits = bits;
  return step;
}

}  // namespace imsmc::oracle::rigorous
