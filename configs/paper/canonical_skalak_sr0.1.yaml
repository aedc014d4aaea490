# The seed paper's canonical capsule case (Das & Thaokar, Fig. 3 curve and Figs. 6, 9): Skalak (C = 1),
# Ca = 0.25, sigma_r = 0.1, eps_r = 1, C_m = 50, G_m = 0, kappa_b = 0.001, t_H = 1, to t = 3000. Paper: oblate,
# then oblate-prolate transition near t = 243 and a prolate steady state.
scene: capsule
# N = 18: the smallest N within 1e-5 of the reference preset in DD over t = 0..3000 (sampled every
# 5) at these tolerances; N = 16 is 2.3e-5 away (benchmarks/time_vs_error.py, cases
# default_n18_rtol1e-6 and default_n16_rtol1e-6, table in docs/performance.md).  The other
# configs of configs/paper/ use 32.
geometry: {n: 18}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.25, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 3000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/canonical_skalak_sr0.1, every: 25.0}
