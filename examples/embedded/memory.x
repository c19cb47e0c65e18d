/* QEMU's mps2-an386 (Cortex-M4 on an MPS2 board): 4 MiB of SSRAM for code at 0, 4 MiB for
   data at 0x20000000. */
MEMORY
{
  FLASH : ORIGIN = 0x00000000, LENGTH = 4096K
  RAM : ORIGIN = 0x20000000, LENGTH = 4096K
}
