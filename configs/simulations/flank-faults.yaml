# Fault list for the single-stage rig with faults local on the flank (docs/faults.md): a pit
# on pinion tooth 3, a chipped tip on wheel tooth 10, Archard wear on the pinion, and a
# designer's tip relief on both gears (the same mechanism as a manufacturing error).
# Active flanks: pinion d 48.3…58.2 mm, wheel d 110.4…120.0 mm; path of contact 13.6 mm.
schema: gearsim.faults/1
faults:
  - {type: spall, gear: stage.pinion, teeth: [3], center_diameter_mm: 54, face_center_fraction: 0.4, length_mm: 1.5, width_mm: 6, depth_um: 25}
  - {type: chip, gear: stage.wheel, teeth: [10], width_fraction: 0.5, height_fraction: 0.1}
  - {type: wear, gear: stage.pinion, shape: archard, amount_um: 1.5}
  - {type: tip_relief, gear: stage.pinion, amount_um: 4, roll_length_mm: 4.7, shape: linear}
  - {type: tip_relief, gear: stage.wheel, amount_um: 4, roll_length_mm: 4.7, shape: linear}
