/* MPS2 with the AN386 FPGA image (Cortex-M4), as QEMU's mps2-an386 maps it: ZBT SSRAM1 at 0
 * (code, 4 MiB) and ZBT SSRAM2/3 at 0x20000000 (data, 4 MiB). */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}
INCLUDE mps2-common.ld
