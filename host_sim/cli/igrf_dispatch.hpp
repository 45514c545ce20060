// Runtime choice of the IGRF truncation degree and scalar type: IgrfModel<T, N> is a template
// on the degree, so the host tool instantiates every N in 1..13 for float and double.
#pragma once
#include <array>

namespace adcs::cli {

inline constexpr int kIgrfMinDegree = 1;
inline constexpr int kIgrfMaxDegree = 13;

struct IgrfQuery {
  double year = 0.0;          //!< [decimal year]
  bool geodetic = false;      //!< true: a/b/c = lat [rad], lon [rad], alt [m] (WGS-84)
  double a = 0.0, b = 0.0, c = 0.0;  //!< geocentric: r [m], colat [rad], lon [rad]
};

/// Field in NED [nT] (geocentric or geodetic, per the query). Throws UsageError for a degree
/// outside 1..13, a year outside the model's 1900..2030 or an invalid position.
std::array<double, 3> igrf_field_nT(const IgrfQuery& q, int degree, bool use_float);

}  // namespace adcs::cli
