// Explicit instantiations of the IGRF model for the configurations the project uses.
#include "estimation/igrf/igrf_model_impl.hpp"

namespace adcs::est {

template class IgrfModel<float, 8>;
template class IgrfModel<float, 10>;
template class IgrfModel<float, 13>;
template class IgrfModel<double, 8>;
template class IgrfModel<double, 10>;
template class IgrfModel<double, 13>;

}  // namespace adcs::est
