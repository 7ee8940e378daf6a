/* The block control of paper 2 ([P2 steps], full-state mode) in closed loop with the discrete
 * motor model ([P2 (4)]) as the plant, both through the C interface imsmc/production_c.h, on the
 * scenario of [P2 scenario] (speed reference 70 sin(3t) rad/s, squared flux 0.2 (1 - e^(-t/0.01))
 * Wb^2, load -1.1 N m, Psi(0) = (0.001, 0.001) Wb), 300 samples of T = 1 ms. Prints the
 * `imsmc check` block_control trace with exact hex floats over semihosting. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "gains.h"
#include "pil_runtime.h"

/* The exact hex-float literal of a float ("-0x1.8p+1"; "0x0p+0"; subnormals "0x0.<f>p-126"). */
static void put_hex(float v) {
  uint32_t bits, fraction;
  int biased, digits = 6, n = 0, e, a, i;
  char text[16];
  memcpy(&bits, &v, sizeof bits);
  if (bits >> 31) pil_puts("-");
  biased = (int)((bits >> 23) & 0xFF);
  fraction = (bits & 0x7FFFFFu) << 1; /* 24 bits: six hex digits */
  if (biased == 0 && fraction == 0) {
    pil_puts("0x0p+0");
    return;
  }
  pil_puts(biased == 0 ? "0x0" : "0x1");
  while (digits > 0 && (fraction & 0xFu) == 0) fraction >>= 4, --digits;
  if (digits > 0) {
    text[n++] = '.';
    for (i = digits - 1; i >= 0; --i) text[n + i] = "0123456789abcdef"[(fraction >> (4 * (digits - 1 - i))) & 0xFu];
    n += digits;
  }
  e = biased == 0 ? -126 : biased - 127;
  a = e < 0 ? -e : e;
  text[n++] = 'p';
  text[n++] = e < 0 ? '-' : '+';
  if (a >= 100) text[n++] = (char)('0' + a / 100);
  if (a >= 10) text[n++] = (char)('0' + a / 10 % 10);
  text[n++] = (char)('0' + a % 10);
  pil_write(text, (size_t)n);
}

static void cell(float v) {
  pil_puts(",");
  put_hex(v);
}

static void put_uint(unsigned v) {
  char d[12];
  int n = 0;
  do d[n++] = (char)('0' + v % 10), v /= 10;
  while (v != 0);
  while (n > 0) pil_write(&d[--n], 1);
}

int main(void) {
  static imsmc_block_control_f control; /* the firmware's state: static, no heap */
  static imsmc_motor_discrete_f motor;
  const imsmc_block_control_gains_f control_gains = fw_gains_block_control_gains();
  const imsmc_motor_discrete_gains_f motor_gains = fw_gains_motor_discrete_gains();
  const imsmc_motor_state_f x0 = {0.0f, 0.001f, 0.001f, 0.0f, 0.0f, 0.0f};
  imsmc_motor_state_f x = x0;
  unsigned k;
  int j;
  if (imsmc_block_control_f_init(&control, &control_gains) != IMSMC_OK) return 1;
  if (imsmc_motor_discrete_f_init(&motor, &motor_gains, &x0) != IMSMC_OK) return 1;
  pil_puts("k,omega,psi_alpha,psi_beta,i_alpha,i_beta,theta,TL,Im_hat,omega_r0,omega_r1,omega_r2,"
           "psi_r0,psi_r1,psi_r2,u_alpha,u_beta\n");
  for (k = 0; k < 300; ++k) {
    imsmc_block_control_in_f in;
    imsmc_block_control_out_f out;
    const float im_hat = imsmc_block_control_f_im_hat(&control);
    in.omega = x.omega, in.i_alpha = x.i_alpha, in.i_beta = x.i_beta;
    in.psi_alpha = x.psi_alpha, in.psi_beta = x.psi_beta, in.TL = -1.1f;
    for (j = 0; j < 3; ++j) {
      const double t = (k + j) * 0.001;
      in.omega_r[j] = (float)(70.0 * sin(3.0 * t));
      in.psi_r[j] = (float)(0.2 * (1.0 - exp(-t / 0.01)));
    }
    if (imsmc_is_fault(imsmc_block_control_f_step(&control, &in, &out))) return 1;
    put_uint(k);
    cell(in.omega), cell(in.psi_alpha), cell(in.psi_beta), cell(in.i_alpha), cell(in.i_beta);
    cell(x.theta), cell(in.TL), cell(im_hat);
    for (j = 0; j < 3; ++j) cell(in.omega_r[j]);
    for (j = 0; j < 3; ++j) cell(in.psi_r[j]);
    cell(out.u[0]), cell(out.u[1]);
    pil_puts("\n");
    if (imsmc_is_fault(imsmc_motor_discrete_f_step(&motor, out.u[0], out.u[1], in.TL, &x))) return 1;
  }
  return 0;
}
