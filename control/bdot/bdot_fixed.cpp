// Explicit instantiation of the B-dot chain for Q fixed point (ADCS1, Cortex-M0): integer
// arithmetic only at run time (num.hpp).
#include "control/bdot/bdot_impl.hpp"
#include "control/bdot/scaling_impl.hpp"

namespace adcs::control::bdot {
template class Bdot<QB>;
template Num<QB>::Real coil_resistance<QB>(const CoilSetParams<QB>&, Num<QB>::Real);
template CoilCommand scale<QB>(const Vec3T<Num<QB>::Dipole>&, const ScalingConfig<QB>&, const Stamped<Num<QB>::Real>&);
}  // namespace adcs::control::bdot
