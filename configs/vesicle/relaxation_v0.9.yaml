# Relaxation of a vesicle of reduced volume v = 0.9 (v = 3V/(4 pi R_A^3)) in no field: from the
# prolate spheroid of that v (axis ratio 1.962) to the prolate equilibrium shape (the stable
# branch for 0.652 < v < 1: Seifert, Berndl & Lipowsky, Phys. Rev. A 44, 1182, 1991).  Units:
# kappa (bending modulus = 1, bending block left at none: the scene adds Helfrich kappa = 1),
# volume radius a, time mu a^3/kappa (t_h = 1).  Expected (tests/validation/test_vesicle.py,
# independent energy minimisation): E/(8 pi kappa) = 1.1896441, uniform tension -4.75908 kappa/a^2,
# DD = 0.318756.  Measured with this file: E/(8 pi) = 1.1896440, tension -4.75907 (uniform to
# 1e-8), DD = 0.318754; largest area/volume excursions 7e-9 / 8e-9 (run time: docs/performance.md).
scene: vesicle
geometry: {n: 32, initial: spheroid, reduced_volume: 0.9}
fluid: {viscosity_ratio: 1.0, t_h: 1.0}
field: {model: none}
dynamics: {t_end: 20.0, method: BDF, rtol: 1.0e-8, atol: 1.0e-11}
output: {dir: runs/vesicle_relaxation_v0.9, every: 0.5}
