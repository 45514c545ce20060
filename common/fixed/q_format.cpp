#include "common/fixed/q_format.hpp"

namespace adcs::fixed {
namespace {
std::uint32_t g_saturations = 0;
}
std::uint32_t saturation_count() { return g_saturations; }
void note_saturation() { ++g_saturations; }
}  // namespace adcs::fixed
