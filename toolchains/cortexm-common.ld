/* Sections shared by both boards (included after MEMORY { FLASH, RAM } and the stack size).
 * Reset handler (hal/cortexm/startup.cpp) copies .data from FLASH and zeroes .bss. */
ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : ALIGN(4) { KEEP(*(.isr_vector)) } > FLASH

  .text : ALIGN(4)
  {
    *(.text .text.*)
    *(.rodata .rodata.*)
    KEEP(*(.init)) KEEP(*(.fini))
    . = ALIGN(4);
  } > FLASH

  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .init_array : ALIGN(4)
  {
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH

  _sidata = LOADADDR(.data);
  .data : ALIGN(4)
  {
    _sdata = .;
    *(.data .data.*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH

  .bss (NOLOAD) : ALIGN(4)
  {
    _sbss = .;
    *(.bss .bss.*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  /* No heap: nothing may call malloc (the image check fails the build if anything does).
   * end/__end__ exist only because newlib objects may reference them. */
  end = _ebss;
  __end__ = _ebss;

  .stack (NOLOAD) : ALIGN(8)
  {
    . = . + __stack_size;
    . = ALIGN(8);
    _estack = .;
  } > RAM

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}
