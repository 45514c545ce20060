// Compiles the header templates for float and double under the flight flags, so that
// warnings (-Wdouble-promotion, -Wshadow, ...) in either instantiation break the build.
#include "estimation/frames/ecef.hpp"
#include "estimation/frames/geodetic.hpp"
#include "estimation/frames/ned.hpp"
#include "estimation/frames/orbit_frame.hpp"

namespace adcs::est {

template math::Mat3<float> dcm_EN<float>(float);
template math::Mat3<double> dcm_EN<double>(double);
template math::Vec3<float> v_E_from_N<float>(const math::Vec3<float>&, const math::Vec3<float>&, float);
template math::Vec3<double> v_E_from_N<double>(const math::Vec3<double>&, const math::Vec3<double>&, double);
template math::Vec3<float> r_N_from_E<float>(const math::Vec3<float>&, float);
template math::Vec3<double> r_N_from_E<double>(const math::Vec3<double>&, double);
template math::Vec3<float> ecef_from_geodetic<float>(const Geodetic<float>&);
template math::Vec3<double> ecef_from_geodetic<double>(const Geodetic<double>&);
template Result<Geodetic<float>> geodetic_from_ecef<float>(const math::Vec3<float>&);
template Result<Geodetic<double>> geodetic_from_ecef<double>(const math::Vec3<double>&);
template Geocentric<float> geocentric_from_ecef<float>(const math::Vec3<float>&);
template Geocentric<double> geocentric_from_ecef<double>(const math::Vec3<double>&);
template math::Mat3<float> dcm_EL<float>(float, float);
template math::Mat3<double> dcm_EL<double>(double, double);
template Result<math::Mat3<float>> dcm_ON<float>(const math::Vec3<float>&, const math::Vec3<float>&);
template Result<math::Mat3<double>> dcm_ON<double>(const math::Vec3<double>&, const math::Vec3<double>&);
template Result<math::Quat<float>> q_ON<float>(const math::Vec3<float>&, const math::Vec3<float>&);
template Result<math::Quat<double>> q_ON<double>(const math::Vec3<double>&, const math::Vec3<double>&);

}  // namespace adcs::est
