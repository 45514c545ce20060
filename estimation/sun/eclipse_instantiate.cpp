// Compiles the eclipse templates for float and double under the flight flags.
#include "estimation/sun/eclipse.hpp"

namespace adcs::est {

template bool in_shadow_cylindrical<float>(const math::Vec3<float>&, const math::Vec3<float>&, float);
template bool in_shadow_cylindrical<double>(const math::Vec3<double>&, const math::Vec3<double>&, double);
template Result<Illumination<float>> illumination_conical<float>(const math::Vec3<float>&,
                                                                 const math::Vec3<float>&, float, float);
template Result<Illumination<double>> illumination_conical<double>(const math::Vec3<double>&,
                                                                   const math::Vec3<double>&, double, double);
template float umbra_cone_length_km<float>(float, float, float);
template double umbra_cone_length_km<double>(double, double, double);

}  // namespace adcs::est
