// Shared helpers for the IGRF tests.
#pragma once
#include "common/math/types.hpp"
#include "estimation/igrf/igrf_model.hpp"

namespace adcs::est::test {

inline double deg(double d) { return math::deg2rad(d); }

/// field_ned_nT with the point in km and degrees (the way BGS prints check values).
template <class T, int N>
math::Vec3<T> ned_at(const IgrfModel<T, N>& m, double r_km, double colat_deg, double lon_deg) {
  const auto b = m.field_ned_nT(static_cast<T>(r_km * 1000.0), static_cast<T>(deg(colat_deg)),
                                static_cast<T>(deg(lon_deg)));
  return b.ok() ? b.value() : math::Vec3<T>::Constant(T(1e30));
}

}  // namespace adcs::est::test
