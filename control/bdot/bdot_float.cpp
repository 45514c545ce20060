// Explicit instantiation of the B-dot chain for float (ADCS2, Cortex-M4F).
#include "control/bdot/bdot_impl.hpp"
#include "control/bdot/scaling_impl.hpp"

namespace adcs::control::bdot {
template class Bdot<float>;
template Num<float>::Real coil_resistance<float>(const CoilSetParams<float>&, Num<float>::Real);
template CoilCommand scale<float>(const Vec3T<Num<float>::Dipole>&, const ScalingConfig<float>&,
                                  const Stamped<Num<float>::Real>&);
}  // namespace adcs::control::bdot
