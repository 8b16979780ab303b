/*
 * Start-up for the QEMU mps2-an386 board (Cortex-M4F), and mps2-an385 (Cortex-M3, for
 * the soft-float thumbv6m build), with newlib's semihosting crt0
 * (--specs=rdimon.specs): a vector table linked at address 0 (test.sh passes
 * -Wl,--section-start=.vectors=0, and -Wl,-u,mps2_vectors so that --gc-sections keeps
 * it) whose reset handler enables the FPU (when there is one) and enters newlib's
 * _start, which sets up the stack and heap from semihosting, clears .bss, runs main
 * and exits through semihosting with main's status (QEMU's exit status). Both boards
 * have RAM at address 0, where QEMU loads the whole image, so nothing is copied.
 */
#include <stdint.h>

extern void _start(void);

typedef void (*handler)(void);

static void reset(void) {
#ifdef __ARM_FP
  /* CPACR: full access to CP10 and CP11 (the FPU) before any floating-point code. */
  *(volatile uint32_t *)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
  _start();
}

static void fault(void) {
  for (;;) {
  }
}

/* Initial stack pointer: the top of SSRAM2/3 (0x20000000, 4 MiB); crt0 moves it. */
__attribute__((section(".vectors"), used)) const handler mps2_vectors[16] = {
    (handler)0x20400000u, reset, fault, fault, fault, fault, fault, 0,
    0,                    0,     0,     fault, fault, 0,     fault, fault,
};
