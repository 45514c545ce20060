// Reset handler and vector table for both QEMU boards (Cortex-M0 and Cortex-M4F).
// Copies .data from flash, zeroes .bss, enables the FPU on the M4F (CPACR CP10/CP11 full
// access), runs static constructors, calls board_entry() and reports its return value as the
// QEMU exit status through semihosting.
#include <cstdint>

#include "hal/cortexm/semihosting.hpp"
#include "hal/cortexm/systick.hpp"

extern "C" {
extern std::uint32_t _sidata[], _sdata[], _edata[], _sbss[], _ebss[], _estack[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
int board_entry();  // defined by each board image (C++ forbids calling main)
void Reset_Handler();
void Default_Handler();
void HardFault_Handler();
void SysTick_Handler();
}

namespace {
using Vector = void (*)();
}

// Initial stack pointer, then the ARMv6-M/ARMv7-M system exceptions (16 entries).
__attribute__((section(".isr_vector"), used)) const Vector g_vector_table[16] = {
    reinterpret_cast<Vector>(_estack), Reset_Handler, Default_Handler, HardFault_Handler,
    Default_Handler, Default_Handler, Default_Handler, nullptr, nullptr, nullptr, nullptr,
    Default_Handler, Default_Handler, nullptr, Default_Handler, SysTick_Handler};

namespace {
// Linker symbols are distinct objects to the language: compute region sizes from addresses.
std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }
}  // namespace

extern "C" void Reset_Handler() {
  const std::uintptr_t data_words = (address(_edata) - address(_sdata)) / 4U;
  for (std::uintptr_t i = 0; i < data_words; ++i) {
    _sdata[i] = _sidata[i];
  }
  const std::uintptr_t bss_words = (address(_ebss) - address(_sbss)) / 4U;
  for (std::uintptr_t i = 0; i < bss_words; ++i) {
    _sbss[i] = 0U;
  }
#if defined(__ARM_FP)
  volatile std::uint32_t* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88U);
  *cpacr |= (0xFU << 20);
  __asm__ volatile("dsb\n isb" ::: "memory");
#endif
  const std::uintptr_t n_init =
      (address(__init_array_end) - address(__init_array_start)) / sizeof(__init_array_start[0]);
  for (std::uintptr_t i = 0; i < n_init; ++i) {
    __init_array_start[i]();
  }
  adcs::hal::semihost::exit(board_entry());
}

extern "C" void Default_Handler() {
  adcs::hal::semihost::write0("FATAL: unexpected exception\n");
  adcs::hal::semihost::exit(3);
}

extern "C" void HardFault_Handler() {
  adcs::hal::semihost::write0("FATAL: HardFault\n");
  adcs::hal::semihost::exit(4);
}

extern "C" void SysTick_Handler() { adcs::hal::systick_wrapped(); }
