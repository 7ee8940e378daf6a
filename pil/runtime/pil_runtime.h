/* Bare-metal runtime of the target-in-the-loop programs (docs/target.md): semihosting output
 * and exit, and the SysTick counter that measures each step. C99; used from C and C++. */
#ifndef IMSMC_PIL_RUNTIME_H
#define IMSMC_PIL_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Buffered write of len bytes to the host's standard output (semihosting SYS_WRITE). */
void pil_write(const char* text, size_t len);
/* Writes a NUL-terminated string. */
void pil_puts(const char* text);
/* Flushes the output buffer. */
void pil_flush(void);
/* Flushes and ends the program with this exit status (semihosting SYS_EXIT_EXTENDED). */
void pil_exit(int status) __attribute__((noreturn));

/* SysTick as a free-running 24-bit down-counter on the processor clock (no interrupt). */
void pil_timer_start(void);
/* The current count (counts down; the elapsed ticks of an interval are (start - end) mod 2^24). */
static inline uint32_t pil_timer_now(void) { return *(volatile uint32_t*)0xE000E018u; }
static inline uint32_t pil_ticks_between(uint32_t start, uint32_t end) { return (start - end) & 0xFFFFFFu; }

#ifdef __cplusplus
}
#endif

#endif /* IMSMC_PIL_RUNTIME_H */
