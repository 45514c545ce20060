/* ADCS2 on QEMU mps2-an386 (Cortex-M4F). The machine has 4 MB at 0x0 and 4 MB at
 * 0x20000000; the ADCS2 budget is 512 KB flash and 128 KB RAM, so that is what we map. */
MEMORY
{
  FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 512K
  RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}
__stack_size = 16K;
INCLUDE cortexm-common.ld
