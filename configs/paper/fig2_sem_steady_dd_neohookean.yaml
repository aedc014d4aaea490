# Das & Thaokar, Fig. 2 (validation): steady-state DD vs Ca with the simplified electrostatic
# model (SEM, no fluid displacement currents), neo-Hookean membrane, C_m = 50, G_m = 0,
# eps_r = 1, sigma_r = 1.  One point of the curve (Ca = 0.1); sweep with
# --set field.ca=0.05 / 0.2 / ... and read summary.json dd_final.
# Paper: BEM-SM steady DD agrees with the small-Ca analytical theory (identical to a Hookean
# membrane; Skalak and neo-Hookean give the same DD) and deviates at higher Ca.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: sem, ca: 0.1, sigma_r: 1.0, eps_r: 1.0, c_m: 50.0, g_m: 0.0}
membrane: {law: neo_hookean, params: {}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: 1000.0, method: BDF, rtol: 1.0e-6, atol: 1.0e-7}
output: {dir: runs/fig2_sem_steady_dd_neohookean, every: 25.0}
