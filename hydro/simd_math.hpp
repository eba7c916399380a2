#pragma once
// sin, cos and exp of four doubles at once (GCC/Clang vector extensions: AVX where the build
// has it, two SSE2 halves otherwise), for the wave field's sums over components. Branch-free,
// so the four lanes cost one evaluation.
//
// sincos4: x = q pi/2 + r with q = round(2x / pi) and r in [-pi/4, pi/4] by a three-part
// Cody-Waite reduction (q pi/2 exact for |q| < 2^20, i.e. |x| < 1.6e6); sin r and cos r by the
// minimax polynomials of Cephes' sin.c (relative error below 2e-16 on the interval); the
// quadrant q mod 4 swaps and signs them. Measured against std::sin/std::cos over
// |x| <= 1e5: within 2.3e-16 absolute (tests/hydro/simd_math_test.cpp).
//
// exp4: x = n ln2 + r, |r| <= ln2 / 2 (two-part ln2), e^r by its Taylor series to r^13
// (remainder below 1e-17 relative), times 2^n built in the exponent bits. x is clamped to
// [-708, 709] (below: e^-708 = 3e-308 instead of a smaller number or 0; above: no overflow).
// Within 2 ulp of std::exp over [-708, 709] (same test).

#include <cstdint>
#include <initializer_list>

// inline throughout, so passing Vec4d by value crosses no ABI (GCC warns without AVX)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

namespace moonpool::hydro::simd {

typedef double Vec4d __attribute__((vector_size(32)));
typedef std::int64_t Vec4i __attribute__((vector_size(32)));

inline Vec4d splat(double x) { return Vec4d{x, x, x, x}; }
inline Vec4d load(const double* p) { return Vec4d{p[0], p[1], p[2], p[3]}; }
inline void store(double* p, Vec4d v) {
  for (int i = 0; i < 4; ++i) p[i] = v[i];
}
inline double sum(Vec4d v) { return (v[0] + v[1]) + (v[2] + v[3]); }

namespace detail {
// 1.5 * 2^52: x + kRound - kRound is x rounded to the nearest integer (|x| < 2^51), and the low
// bits of x + kRound hold that integer
constexpr double kRound = 6755399441055744.0;
inline Vec4d select(Vec4i mask, Vec4d a, Vec4d b) {
  return reinterpret_cast<Vec4d>((mask & reinterpret_cast<Vec4i>(a)) | (~mask & reinterpret_cast<Vec4i>(b)));
}
}  // namespace detail

// sin(x) and cos(x) per lane
inline void sincos4(Vec4d x, Vec4d& s, Vec4d& c) {
  using detail::kRound;
  // pi/2 in three parts, the first two of 33 bits (fdlibm's pio2_1, pio2_2, pio2_3)
  constexpr double kPio2_1 = 1.57079632673412561417e+00;
  constexpr double kPio2_2 = 6.07710050630396597660e-11;
  constexpr double kPio2_3 = 2.02226624871116645580e-21;
  constexpr double k2OverPi = 6.36619772367581382433e-01;
  const Vec4d shifted = x * k2OverPi + kRound;
  const Vec4d q = shifted - kRound;
  const Vec4i quadrant = reinterpret_cast<Vec4i>(shifted);  // low bits: q mod 2^51
  const Vec4d r = ((x - q * kPio2_1) - q * kPio2_2) - q * kPio2_3;
  const Vec4d z = r * r;
  // Cephes sin.c coefficients, valid on [-pi/4, pi/4]
  const Vec4d ps = ((((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z +
                        2.75573136213857245213e-6) * z - 1.98412698295895385996e-4) * z +
                      8.33333333332211858878e-3) * z - 1.66666666666666307295e-1));
  const Vec4d sin_r = r + r * z * ps;
  const Vec4d pc = ((((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z -
                         2.75573141792967388112e-7) * z + 2.48015872888517045348e-5) * z -
                       1.38888888888730564116e-3) * z + 4.16666666666665929218e-2));
  const Vec4d cos_r = (1.0 - 0.5 * z) + z * z * pc;
  // quadrant 0: (s, c); 1: (c, -s); 2: (-s, -c); 3: (-c, s)
  const Vec4i odd = (quadrant & 1) != 0;
  const Vec4d s0 = detail::select(odd, cos_r, sin_r);
  const Vec4d c0 = detail::select(odd, sin_r, cos_r);
  const Vec4i sign_bit = reinterpret_cast<Vec4i>(splat(-0.0));
  const Vec4i s_neg = ((quadrant & 2) != 0) & sign_bit;
  const Vec4i c_neg = (((quadrant + 1) & 2) != 0) & sign_bit;
  s = reinterpret_cast<Vec4d>(reinterpret_cast<Vec4i>(s0) ^ s_neg);
  c = reinterpret_cast<Vec4d>(reinterpret_cast<Vec4i>(c0) ^ c_neg);
}

// e^x per lane, x clamped to [-708, 709]
inline Vec4d exp4(Vec4d x) {
  using detail::kRound;
  constexpr double kLog2e = 1.44269504088896340736e+00;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 32 bits: n ln2_hi exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  x = detail::select(x < -708.0, splat(-708.0), x);
  x = detail::select(x > 709.0, splat(709.0), x);
  const Vec4d shifted = x * kLog2e + kRound;
  const Vec4d n = shifted - kRound;
  const Vec4d r = (x - n * kLn2Hi) - n * kLn2Lo;
  // Taylor series of e^r, Horner from r^13 / 13!
  Vec4d p = splat(1.0 / 6227020800.0);
  for (const double c : {1.0 / 479001600.0, 1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0,
                         1.0 / 5040.0, 1.0 / 720.0, 1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0})
    p = p * r + c;
  // 2^n in the exponent field: (n + 1023) << 52, n from the low bits of `shifted`
  const Vec4i ni = reinterpret_cast<Vec4i>(shifted) - reinterpret_cast<Vec4i>(splat(kRound));
  const Vec4d scale = reinterpret_cast<Vec4d>((ni + 1023) << 52);
  return p * scale;
}

}  // namespace moonpool::hydro::simd

#pragma GCC diagnostic pop
