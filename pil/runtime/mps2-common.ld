/* Sections of the MPS2 target-in-the-loop programs; the board scripts (mps2-an386.ld,
 * mps2-an500.ld) define the FLASH and RAM regions and include this file. */
ENTRY(Reset_Handler)

SECTIONS
{
  .text : {
    KEEP(*(.vectors))
    *(.text .text.*)
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH
  . = ALIGN(4);
  __data_load__ = .;
  .data : AT(__data_load__) {
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM
  .bss (NOLOAD) : {
    __bss_start__ = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM
  /* newlib's sbrk (nosys.specs) grows the heap from `end`; the programs never allocate. */
  end = .;
  __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
}
