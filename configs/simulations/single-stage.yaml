# Example simulation file: the single-stage rig of configs/single-stage.yaml, 0.5 s at the
# bench's 78.125 kHz. Run: gearsim simulate configs/simulations/single-stage.yaml -o out.h5
# (this folder is not embedded as gearbox presets; schema in docs/hdf5-schema.md)
schema: gearsim.simulation/1
gearbox: ../single-stage.yaml     # resolved against this file's folder
rig: single-stage
operating_point:
  speed_rpm: 1000                 # of speed_body; "" = the motor
  speed_body: pinion
  pinion_torque_n_m: 20           # replaces the rig's brake torque (T_brake = T1 z2/z1)
duration_s: 0.5
settle_s: 0.05
sample_rate_hz: 78125
rtol: 1.0e-6
atol_um: 1.0e-4
integrator: rk4                  # fixed step (default); adams/bdf: CVODE with rtol, atol_um
seed: 1
outputs:
  bearings: A, C
