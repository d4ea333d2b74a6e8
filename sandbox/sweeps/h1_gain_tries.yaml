# docs/results.md, H1, "What it took": two of the gain tries on the quasi-static
# H1 (h1_table_push_t008.yaml): the wrists' posture damping raised to kd 4
# (above 2 M_jj / dt; 10 ms of the run) and the hand position gains at 400 N/m
# instead of 1500 (the whole 11 s). tasks.1/2 are rh_pos/lh_pos, tasks.10 the
# posture of h1_controller.yaml.
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h1_gain_tries.yaml
scenario: ../scenarios/h1_table_push_t008.yaml
cases:
  - {}
  - {controller.tasks.1.kp: 400, controller.tasks.2.kp: 400}
  - {scenario.duration: 0.01, controller.tasks.10.kd.l_wrist_prosup: 4, controller.tasks.10.kd.l_wrist_pitch: 4,
     controller.tasks.10.kd.l_wrist_yaw: 4, controller.tasks.10.kd.r_wrist_prosup: 4,
     controller.tasks.10.kd.r_wrist_pitch: 4, controller.tasks.10.kd.r_wrist_yaw: 4}
metrics:
  - max_abs_joint_velocity
  - failed_steps
  - fell
  - force_rms_error
  - force_steady_time
  - force_peak_error_after_transition
