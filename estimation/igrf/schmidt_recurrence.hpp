// Compile-time constants of the Schmidt semi-normalised associated Legendre recurrence, with
// the sin^m(theta) factor taken out so that nothing is ever divided by sin(theta) (pole-safe).
//
// With x = cos(theta), u = sin(theta) and P(n,m) the Schmidt semi-normalised function,
// write P(n,m) = u^m R(n,m)(x). R is a polynomial in x and obeys (for fixed m)
//   R(m,m)   = d(m),  d(0) = d(1) = 1,  d(m) = d(m-1) sqrt((2m-1)/(2m))       (m >= 2)
//   R(n,m)   = a(n,m) x R(n-1,m) - b(n,m) R(n-2,m)                              (n > m)
//   a(n,m)   = (2n-1)/sqrt(n^2-m^2),  b(n,m) = sqrt((n-1)^2-m^2)/sqrt(n^2-m^2)
// which is the usual Schmidt column recurrence (e.g. Langel 1987, "The main field", in
// Geomagnetism vol. 1, eq. 4.30 ff.; Wertz 1978 App. H) divided by u^m.
#pragma once

namespace adcs::est::igrf_detail {

/// sqrt for constant expressions (C++17 std::sqrt is not constexpr). Newton's iteration,
/// bounded to 64 steps: converges to the last bit for the arguments used here (0..700).
constexpr double constexpr_sqrt(double v) {
  if (v <= 0.0) return 0.0;
  double y = v > 1.0 ? v : 1.0;
  for (int i = 0; i < 64; ++i) {
    const double next = 0.5 * (y + v / y);
    if (next == y) break;
    y = next;
  }
  return y;
}

/// Triangular index of (n, m), 0 <= m <= n.
constexpr int tri(int n, int m) { return n * (n + 1) / 2 + m; }

template <class T, int N>
struct SchmidtRecurrence {
  static constexpr int kSize = (N + 1) * (N + 2) / 2;
  T a[kSize]{};     //!< a(n,m), 0 for n <= m
  T b[kSize]{};     //!< b(n,m), 0 for n <= m
  T diag[N + 1]{};  //!< d(m) = R(m,m)

  constexpr SchmidtRecurrence() {
    double d = 1.0;
    for (int m = 0; m <= N; ++m) {
      if (m >= 2) d *= constexpr_sqrt((2.0 * m - 1.0) / (2.0 * m));
      diag[m] = static_cast<T>(d);
      for (int n = m + 1; n <= N; ++n) {
        const double den = constexpr_sqrt(double(n * n - m * m));
        a[tri(n, m)] = static_cast<T>((2.0 * n - 1.0) / den);
        b[tri(n, m)] = static_cast<T>(constexpr_sqrt(double((n - 1) * (n - 1) - m * m)) / den);
      }
    }
  }
};

template <class T, int N>
inline constexpr SchmidtRecurrence<T, N> kSchmidt{};

}  // namespace adcs::est::igrf_detail
