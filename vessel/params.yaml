# milliAmpere: every number of the vessel model, with unit and source.
# Structure: Bitar 2021 thesis eqs. (2.1)-(2.8). Coefficients: A. A. Pedersen, "Optimization based
# system identification for the milliAmpere ferry", MSc thesis, NTNU 2019 (hdl 11250/2625699), as
# quoted identically by public implementations that credit him (../shared/reference/milliampere-model.md).
# Entries marked "choice" are ours, not the thesis's; they are named here and nowhere else.

geometry:
  length:        {value: 5.0,  unit: m, source: "thesis Table 2.1"}
  beam:          {value: 2.8,  unit: m, source: "thesis Table 2.1"}
  thruster_x:    {value: [1.8, -1.8], unit: m, source: "thesis Table 2.1; Papers E, F (fore, aft on the centre line)"}

inertia:
  m11: {value: 2389.657, unit: kg,    source: "Pedersen 2019"}
  m22: {value: 2533.911, unit: kg,    source: "Pedersen 2019"}
  m23: {value: 62.386,   unit: kg m,  source: "Pedersen 2019"}
  m32: {value: 28.141,   unit: kg m,  source: "Pedersen 2019"}
  m33: {value: 5068.910, unit: kg m2, source: "Pedersen 2019"}

damping:
  X_u:    {value: -27.632,   unit: N s/m,      source: "Pedersen 2019"}
  X_absu_u: {value: -110.064, unit: N s2/m2,   source: "Pedersen 2019"}
  X_uuu:  {value: -13.965,   unit: N s3/m3,    source: "Pedersen 2019"}
  Y_v:    {value: -52.947,   unit: N s/m,      source: "Pedersen 2019"}
  Y_absv_v: {value: -116.486, unit: N s2/m2,   source: "Pedersen 2019"}
  Y_absr_v: {value: -1540.383, unit: N s2/m,   source: "Pedersen 2019"}
  Y_vvv:  {value: -24.313,   unit: N s3/m3,    source: "Pedersen 2019"}
  Y_r:    {value: 24.732,    unit: N s,        source: "Pedersen 2019"}
  Y_absv_r: {value: 572.141, unit: N s2/m,     source: "Pedersen 2019"}
  Y_absr_r: {value: -115.456, unit: N s2,      source: "Pedersen 2019"}
  N_v:    {value: 3.5241,    unit: N s,        source: "Pedersen 2019"}
  N_absv_v: {value: -0.832,  unit: N s2/m,     source: "Pedersen 2019"}
  N_absr_v: {value: 336.827, unit: N s2,       source: "Pedersen 2019"}
  N_r:    {value: -122.860,  unit: N m s,      source: "Pedersen 2019"}
  N_absv_r: {value: -121.957, unit: N m s2/m,  source: "Pedersen 2019"}
  N_absr_r: {value: -874.428, unit: N m s2,    source: "Pedersen 2019"}
  N_rrr:  {value: 0.0,       unit: N m s3,     source: "Pedersen 2019"}

thrusters:
  force_max:     {value: 500.0, unit: N,     source: "Pedersen 2019; gives Paper F's |X|,|Y| <= 1000 N, |N| <= 1800 N m"}
  azimuth_rate_max: {value: 0.6109, unit: rad/s, source: "about 35 deg/s, Pedersen 2019 Table 3.9 (34.46 and 37.53 deg/s)"}
  rpm_max:       {value: 1000.0, unit: rpm,  source: "choice: the bollard-pull polynomial is not public; f = k n|n| with f(rpm_max) = force_max"}
  propeller_time_constant: {value: 0.3, unit: s, source: "choice: first-order propeller response (thesis Ch. 3.1 names the structure only)"}
  azimuth_gain:  {value: 5.0,  unit: 1/s,    source: "choice: azimuth servo is a saturated proportional loop (thesis Ch. 3.1), rate-limited by azimuth_rate_max"}

wind:
  rho_air:       {value: 1.225, unit: kg/m3, source: "ISA sea level"}
  area_frontal:  {value: 2.9,  unit: m2, source: "public course work on milliAmpere (unverified)"}
  area_lateral:  {value: 8.6,  unit: m2, source: "public course work on milliAmpere (unverified)"}
  length_overall: {value: 5.0, unit: m,  source: "thesis Table 2.1"}
  s_L:           {value: 0.0,  unit: m,  source: "public course work on milliAmpere (unverified)"}
  H_L:           {value: 1.0,  unit: m,  source: "public course work on milliAmpere (unverified)"}
  delta:         {value: 0.8,  unit: "-", source: "Blendermann 1994 via public course work (unverified)"}
  kappa:         {value: 1.1,  unit: "-", source: "Blendermann 1994 via public course work (unverified)"}
  CD_t:          {value: 0.9,  unit: "-", source: "Blendermann 1994 via public course work (unverified)"}
  CD_lAF:        {value: 0.475, unit: "-", source: "Blendermann 1994 via public course work (unverified)"}
