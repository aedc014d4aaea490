# Das & Thaokar, Fig. 12 (membrane capacitance): Skalak capsule, Ca = 0.25, sigma_r = 0.1,
# C_m = 1 (curves C_m = 1, 50, 100), G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001.
# Paper: larger C_m -> slower response and larger intermediate extremum (prolate for
# sigma_r = 10, oblate for sigma_r = 0.1); C_m = 1 gives only a very small oblate dip at
# sigma_r = 0.1; the steady prolate DD does not depend on C_m.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.25, sigma_r: 0.1, eps_r: 1.0, c_m: 1.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 1000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig12_cm1_sr0.1_skalak, every: 10.0}
