# seed 000 Table 4.2 subjects and the human-model profiles they draw from (docs/SEED000.md, D14).
# Each parameter is [mean, sd]; a subject draws every parameter once from its own seeded stream
# (Rng(subject_seed, "subject/<index>")), clipped to [0.2, 3] x mean. Sources of the means:
#   reaction_time_s      visual choice/correction reaction 0.2-0.3 s (Welford; Card, Moran & Newell's
#                        "perceive-decide-act" cycle ~0.24 s)
#   fitts_a_s, fitts_b   3-D hand pointing in VR, a ~0.2-0.4 s, b ~0.1-0.2 s/bit (MacKenzie 1992;
#                        slower in VR than on a desk); a novice with the VMS is slower (Table 4.2 "No")
#   tremor_amplitude_m   physiological tremor of an outstretched hand 0.1-1 mm rms at 8-12 Hz
#   perception_noise_m   judging a 3-D position on a monoscopic display, a few mm to 1 cm
#   gesture_time_s       closing a hand ~0.15-0.3 s
#   correction_gain      fraction of a seen error a corrective submovement removes (intermittent control)
#   view_adjust_s        one head movement (eq. 3.2) to see past drawn obstacles, paid each time the
#                        tip or the ball is hidden (section 4.2.2's explanation); a head-and-eye
#                        reorientation plus re-fixation, ~0.5-1.5 s (chosen)
#   key_press_s          finding and pressing a key (keystroke-level model: 0.2 s, K = 0.12-0.28 s)
#   key_release_lag_s    simple reaction to "there" ~0.2 s
#   release_anticipation how much of the coasting distance the subject anticipates
#   teach_box_overhead_s enable switch + axis key on the pendant (section 4.2.2 "multiple keys")
#   endpoint_sd_m,       signal-dependent endpoint noise of a reach (Harris & Wolpert 1998):
#   endpoint_sd_per_speed_s  sd along the reach = a + b * D / T (Schmidt et al. 1979's effective
#                        width grows linearly with the mean speed), across it half of that (van Beers,
#                        Haggard & Wolpert 2004); a 30 cm reach in 0.8 s ends with sd ~ 1 cm along it,
#                        within the 0.5-1.5 cm reported for 3-D reaches without sight of the hand
#                        (chosen in that range, not fitted)
#   obstacle_margin_m    height a subject plans to keep the tip above an obstacle (judged by eye;
#                        the fingers hang 12 mm below the tcp, a novice cuts it finer)
# All subjects had teach-box and keyboard experience (Table 4.2), so both profiles share the jog
# parameters; only the VMS-related ones differ.
# hands (not drawn): how the profile's subjects use their hands with the VMS (section 4.1).
#   right          the right hand's grasp (gesture 0) on the tip only (what every case used so far)
#   two_hand_hold  Fig. 4.5's two-handed operation: on the last leg to each ball the left hand goes
#                  to the upper arm, holds it (gesture 1 on the left: joints 1 and 2 still) for the
#                  homing-in corrections once the tip is over the ball, and lets go when the ball is
#                  reached (docs/SEED000.md, "Two hands"). The thesis does not say which technique its
#                  subjects used in the positioning task; right is kept so the tables stay as they were.
#   A scenario's operator key `hands` overrides the profile (a sweep: --grid operator.hands=...).
profiles:
  novice:
    reaction_time_s: [0.28, 0.03]
    fitts_a_s: [0.35, 0.05]
    fitts_b_s_per_bit: [0.20, 0.03]
    tremor_amplitude_m: [0.0006, 0.0002]
    tremor_frequency_hz: [9.0, 1.0]
    perception_noise_m: [0.005, 0.001]
    gesture_time_s: [0.25, 0.04]
    correction_gain: [0.7, 0.08]
    view_adjust_s: [1.2, 0.3]
    key_press_s: [0.22, 0.03]
    key_release_lag_s: [0.22, 0.03]
    release_anticipation: [0.6, 0.1]
    teach_box_overhead_s: [0.45, 0.08]
    obstacle_margin_m: [0.05, 0.015]
    endpoint_sd_m: [0.002, 0.0005]
    endpoint_sd_per_speed_s: [0.022, 0.004]
    hands: right
  experienced:
    reaction_time_s: [0.24, 0.02]
    fitts_a_s: [0.25, 0.04]
    fitts_b_s_per_bit: [0.14, 0.02]
    tremor_amplitude_m: [0.0005, 0.0001]
    tremor_frequency_hz: [9.0, 1.0]
    perception_noise_m: [0.004, 0.0008]
    gesture_time_s: [0.18, 0.03]
    correction_gain: [0.85, 0.05]
    view_adjust_s: [0.8, 0.2]
    key_press_s: [0.22, 0.03]
    key_release_lag_s: [0.22, 0.03]
    release_anticipation: [0.6, 0.1]
    teach_box_overhead_s: [0.45, 0.08]
    obstacle_margin_m: [0.07, 0.01]
    endpoint_sd_m: [0.002, 0.0005]
    endpoint_sd_per_speed_s: [0.018, 0.003]
    hands: right
# What a subject learns from a collision (the experiment repeats a case until --trials successes,
# docs/SEED000.md D18): rule none (every attempt plans with the drawn margin) or margin_step (each
# collision so far in this case adds margin_per_failure_m above the obstacles). Chosen, not from the
# thesis; docs/SEED000.md compares both with Tables 4.3-4.5.
learning:
  rule: margin_step
  margin_per_failure_m: 0.01
# Table 4.2
subjects:
  - {id: A, profile: novice, gender: male, age: 23, hand: right, vms_experience: false, teach_box_experience: true, keyboard_experience: true}
  - {id: B, profile: novice, gender: male, age: 23, hand: right, vms_experience: false, teach_box_experience: true, keyboard_experience: true}
  - {id: C, profile: experienced, gender: male, age: 24, hand: right, vms_experience: true, teach_box_experience: true, keyboard_experience: true}
