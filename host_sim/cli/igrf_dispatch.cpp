#include "host_sim/cli/igrf_dispatch.hpp"

#include <cstdio>
#include <string>
#include <utility>

#include "estimation/igrf/igrf_model_impl.hpp"
#include "host_sim/cli/cli_common.hpp"

namespace adcs::cli {
namespace {

using Fn = std::array<double, 3> (*)(const IgrfQuery&);

template <class T, int N>
std::array<double, 3> eval(const IgrfQuery& q) {
  est::IgrfModel<T, N> m;
  if (m.set_date(static_cast<T>(q.year)) != Status::Ok) {
    char year[32];
    std::snprintf(year, sizeof year, "%g", q.year);
    throw UsageError(std::string("--year ") + year + ": date out of range: IGRF-14 is valid " +
                     std::to_string(static_cast<int>(est::kIgrfFirstYear)) + ".." +
                     std::to_string(static_cast<int>(est::kIgrfLastYear)));
  }
  const Result<math::Vec3<T>> b =
      q.geodetic ? m.field_geodetic_ned_nT(static_cast<T>(q.a), static_cast<T>(q.b), static_cast<T>(q.c))
                 : m.field_ned_nT(static_cast<T>(q.a), static_cast<T>(q.b), static_cast<T>(q.c));
  if (!b.ok()) {
    throw UsageError(std::string("invalid position for IGRF: ") + to_string(b.status()));
  }
  return {static_cast<double>(b.value().x()), static_cast<double>(b.value().y()),
          static_cast<double>(b.value().z())};
}

template <class T, int... I>
constexpr std::array<Fn, sizeof...(I)> table(std::integer_sequence<int, I...> /*unused*/) {
  return {&eval<T, I + kIgrfMinDegree>...};
}

constexpr auto kDouble = table<double>(std::make_integer_sequence<int, kIgrfMaxDegree>{});
constexpr auto kFloat = table<float>(std::make_integer_sequence<int, kIgrfMaxDegree>{});

}  // namespace

std::array<double, 3> igrf_field_nT(const IgrfQuery& q, int degree, bool use_float) {
  if (degree < kIgrfMinDegree || degree > kIgrfMaxDegree) {
    throw UsageError("--max-degree " + std::to_string(degree) + ": supported degrees are " +
                     std::to_string(kIgrfMinDegree) + ".." + std::to_string(kIgrfMaxDegree));
  }
  const auto i = static_cast<std::size_t>(degree - kIgrfMinDegree);
  return use_float ? kFloat[i](q) : kDouble[i](q);
}

}  // namespace adcs::cli
