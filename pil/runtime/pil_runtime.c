/* Semihosting (Arm's "Semihosting for AArch32 and AArch64", operations SYS_OPEN, SYS_WRITE,
 * SYS_EXIT_EXTENDED through BKPT 0xAB on M-profile) and SysTick (Armv7-M ARM, B3.3). */
#include "pil_runtime.h"

enum { kSysOpen = 0x01, kSysWrite = 0x05, kSysExitExtended = 0x20 };
enum { kApplicationExit = 0x20026 };

static int semihost(int op, void* args) {
  register int r0 __asm__("r0") = op;
  register void* r1 __asm__("r1") = args;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

static char buffer[512];
static size_t used;
static int stdout_handle = -1;

void pil_flush(void) {
  if (used == 0) return;
  if (stdout_handle < 0) {
    /* ":tt" opened for writing ("w", mode 4) is the host console. */
    uint32_t open_args[3] = {(uint32_t)(uintptr_t)":tt", 4u, 3u};
    stdout_handle = semihost(kSysOpen, open_args);
  }
  uint32_t args[3] = {(uint32_t)stdout_handle, (uint32_t)(uintptr_t)buffer, (uint32_t)used};
  (void)semihost(kSysWrite, args);
  used = 0;
}

void pil_write(const char* text, size_t len) {
  for (size_t i = 0; i < len; ++i) {
    if (used == sizeof buffer) pil_flush();
    buffer[used++] = text[i];
  }
}

void pil_puts(const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  pil_write(text, n);
}

void pil_exit(int status) {
  pil_flush();
  uint32_t args[2] = {kApplicationExit, (uint32_t)status};
  for (;;) (void)semihost(kSysExitExtended, args);
}

void pil_timer_start(void) {
  volatile uint32_t* const syst = (volatile uint32_t*)0xE000E010u;
  syst[0] = 0;          /* CSR: off while configuring */
  syst[1] = 0xFFFFFFu;  /* RVR: the full 24-bit range */
  syst[2] = 0;          /* CVR: any write clears it; it reloads on the next tick */
  syst[0] = 5u;         /* CSR: ENABLE | CLKSOURCE (processor clock), no interrupt */
}
