# Das & Thaokar, Fig. 18 (base of fig18_sweep_skalak.yaml): Skalak (C = 1) capsule, BEM-CM, C_m = 50,
# G_m = 0, eps_r = 1, t_H = 1, kappa_b = 0.001, Ca and sigma_r set by the sweep.
# Runs until steady (dynamics.steady_criterion remaining: node coordinates within 1e-4 of their
# end, the figure's resolution in DD; electric unknowns within 1e-2; docs/outputs.md) or until a
# guard ends them (breakup / failed).  At sigma_r = 0.1 the membrane charges with
# t_cap = C_m (1/2 + 1/sigma_r) = 525: steady at t ~ 3500-5000; at sigma_r = 10, t_cap = 30.
# BDF rtol 1e-5: its error in DD on the canonical trajectory (case default_n32_rtol1e-5 of
# benchmarks/time_vs_error.py, docs/performance.md) lies below the figure's steady tolerance 1e-4.
scene: capsule
geometry: {n: 32}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: capacitor, ca: 0.25, sigma_r: 0.1, eps_r: 1.0, c_m: 50.0, g_m: 0.0,
        params: {charge_convection: false}}  # the paper's BEM-CM
membrane: {law: skalak, params: {C: 1.0}}
bending: {model: helfrich, kappa_b: 0.001}
dynamics: {t_end: steady, t_max: 6000.0, method: BDF, rtol: 1.0e-5, atol: 1.0e-7,
           steady_shape_tol: 1.0e-4, steady_electric_tol: 1.0e-2}
output: {dir: runs/fig18_base_skalak, every: 50.0}
