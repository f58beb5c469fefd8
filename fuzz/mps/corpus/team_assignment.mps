* Min-max subteam formation, as in the HULK paper's "Redundancy-aware Subteam Formation"
* (t_ik as in its eq. (8), label eq:robot-task-time): 12 robots (4 UGVs: carry 2, sense 1;
* 4 UAVs: sense 2; 4 arms: carry 1, manip 2) each join at most one of 3 subteams A, B, C;
* each subteam needs at least A: carry 3, sense 2, manip 2; B: carry 2, sense 3;
* C: carry 1, sense 1, manip 2. t_ik = availability + distance / speed is when robot i can
* start in subteam k. Minimize T subject to T >= t_ik b_ik, b_i_k binary, T >= 0.
* Optimum: T = 5.7 (cbc 2.10.8, `cbc team_assignment.mps -solve -quit`, agrees). By hand:
* manip needs an arm in A and another in C; the fastest such pair is arm1 in A (3.8) and
* arm2 in C (5.7), every other pair takes 8.9 or more, so T >= 5.7; and A = {ugv1, uav1,
* arm1}, B = {ugv3, uav2}, C = {uav4, arm2} meets every lower bound with all t_ik <= 5.7.
NAME team_assignment
ROWS
 N  makespan
 G  time_ugv1_A
 G  time_ugv1_B
 G  time_ugv1_C
 G  time_ugv2_A
 G  time_ugv2_B
 G  time_ugv2_C
 G  time_ugv3_A
 G  time_ugv3_B
 G  time_ugv3_C
 G  time_ugv4_A
 G  time_ugv4_B
 G  time_ugv4_C
 G  time_uav1_A
 G  time_uav1_B
 G  time_uav1_C
 G  time_uav2_A
 G  time_uav2_B
 G  time_uav2_C
 G  time_uav3_A
 G  time_uav3_B
 G  time_uav3_C
 G  time_uav4_A
 G  time_uav4_B
 G  time_uav4_C
 G  time_arm1_A
 G  time_arm1_B
 G  time_arm1_C
 G  time_arm2_A
 G  time_arm2_B
 G  time_arm2_C
 G  time_arm3_A
 G  time_arm3_B
 G  time_arm3_C
 G  time_arm4_A
 G  time_arm4_B
 G  time_arm4_C
 L  one_ugv1
 L  one_ugv2
 L  one_ugv3
 L  one_ugv4
 L  one_uav1
 L  one_uav2
 L  one_uav3
 L  one_uav4
 L  one_arm1
 L  one_arm2
 L  one_arm3
 L  one_arm4
 G  need_A_carry
 G  need_A_sense
 G  need_A_manip
 G  need_B_carry
 G  need_B_sense
 G  need_C_carry
 G  need_C_sense
 G  need_C_manip
COLUMNS
 T  makespan  1
 T  time_ugv1_A  1
 T  time_ugv1_B  1
 T  time_ugv1_C  1
 T  time_ugv2_A  1
 T  time_ugv2_B  1
 T  time_ugv2_C  1
 T  time_ugv3_A  1
 T  time_ugv3_B  1
 T  time_ugv3_C  1
 T  time_ugv4_A  1
 T  time_ugv4_B  1
 T  time_ugv4_C  1
 T  time_uav1_A  1
 T  time_uav1_B  1
 T  time_uav1_C  1
 T  time_uav2_A  1
 T  time_uav2_B  1
 T  time_uav2_C  1
 T  time_uav3_A  1
 T  time_uav3_B  1
 T  time_uav3_C  1
 T  time_uav4_A  1
 T  time_uav4_B  1
 T  time_uav4_C  1
 T  time_arm1_A  1
 T  time_arm1_B  1
 T  time_arm1_C  1
 T  time_arm2_A  1
 T  time_arm2_B  1
 T  time_arm2_C  1
 T  time_arm3_A  1
 T  time_arm3_B  1
 T  time_arm3_C  1
 T  time_arm4_A  1
 T  time_arm4_B  1
 T  time_arm4_C  1
 MARKER0  'MARKER'  'INTORG'
 b_ugv1_A  time_ugv1_A  -1.4
 b_ugv1_A  one_ugv1  1
 b_ugv1_A  need_A_carry  2
 b_ugv1_A  need_A_sense  1
 b_ugv1_B  time_ugv1_B  -9.9
 b_ugv1_B  one_ugv1  1
 b_ugv1_B  need_B_carry  2
 b_ugv1_B  need_B_sense  1
 b_ugv1_C  time_ugv1_C  -7.1
 b_ugv1_C  one_ugv1  1
 b_ugv1_C  need_C_carry  2
 b_ugv1_C  need_C_sense  1
 b_ugv2_A  time_ugv2_A  -10
 b_ugv2_A  one_ugv2  1
 b_ugv2_A  need_A_carry  2
 b_ugv2_A  need_A_sense  1
 b_ugv2_B  time_ugv2_B  -9.1
 b_ugv2_B  one_ugv2  1
 b_ugv2_B  need_B_carry  2
 b_ugv2_B  need_B_sense  1
 b_ugv2_C  time_ugv2_C  -4
 b_ugv2_C  one_ugv2  1
 b_ugv2_C  need_C_carry  2
 b_ugv2_C  need_C_sense  1
 b_ugv3_A  time_ugv3_A  -6.3
 b_ugv3_A  one_ugv3  1
 b_ugv3_A  need_A_carry  2
 b_ugv3_A  need_A_sense  1
 b_ugv3_B  time_ugv3_B  -4
 b_ugv3_B  one_ugv3  1
 b_ugv3_B  need_B_carry  2
 b_ugv3_B  need_B_sense  1
 b_ugv3_C  time_ugv3_C  -7.2
 b_ugv3_C  one_ugv3  1
 b_ugv3_C  need_C_carry  2
 b_ugv3_C  need_C_sense  1
 b_ugv4_A  time_ugv4_A  -13.1
 b_ugv4_A  one_ugv4  1
 b_ugv4_A  need_A_carry  2
 b_ugv4_A  need_A_sense  1
 b_ugv4_B  time_ugv4_B  -7.4
 b_ugv4_B  one_ugv4  1
 b_ugv4_B  need_B_carry  2
 b_ugv4_B  need_B_sense  1
 b_ugv4_C  time_ugv4_C  -11.1
 b_ugv4_C  one_ugv4  1
 b_ugv4_C  need_C_carry  2
 b_ugv4_C  need_C_sense  1
 b_uav1_A  time_uav1_A  -1
 b_uav1_A  one_uav1  1
 b_uav1_A  need_A_sense  2
 b_uav1_B  time_uav1_B  -2.2
 b_uav1_B  one_uav1  1
 b_uav1_B  need_B_sense  2
 b_uav1_C  time_uav1_C  -2.2
 b_uav1_C  one_uav1  1
 b_uav1_C  need_C_sense  2
 b_uav2_A  time_uav2_A  -5.1
 b_uav2_A  one_uav2  1
 b_uav2_A  need_A_sense  2
 b_uav2_B  time_uav2_B  -2.3
 b_uav2_B  one_uav2  1
 b_uav2_B  need_B_sense  2
 b_uav2_C  time_uav2_C  -4.3
 b_uav2_C  one_uav2  1
 b_uav2_C  need_C_sense  2
 b_uav3_A  time_uav3_A  -5.1
 b_uav3_A  one_uav3  1
 b_uav3_A  need_A_sense  2
 b_uav3_B  time_uav3_B  -6.5
 b_uav3_B  one_uav3  1
 b_uav3_B  need_B_sense  2
 b_uav3_C  time_uav3_C  -5.1
 b_uav3_C  one_uav3  1
 b_uav3_C  need_C_sense  2
 b_uav4_A  time_uav4_A  -2.4
 b_uav4_A  one_uav4  1
 b_uav4_A  need_A_sense  2
 b_uav4_B  time_uav4_B  -2.4
 b_uav4_B  one_uav4  1
 b_uav4_B  need_B_sense  2
 b_uav4_C  time_uav4_C  -3.3
 b_uav4_C  one_uav4  1
 b_uav4_C  need_C_sense  2
 b_arm1_A  time_arm1_A  -3.8
 b_arm1_A  one_arm1  1
 b_arm1_A  need_A_carry  1
 b_arm1_A  need_A_manip  2
 b_arm1_B  time_arm1_B  -15.1
 b_arm1_B  one_arm1  1
 b_arm1_B  need_B_carry  1
 b_arm1_C  time_arm1_C  -11.2
 b_arm1_C  one_arm1  1
 b_arm1_C  need_C_carry  1
 b_arm1_C  need_C_manip  2
 b_arm2_A  time_arm2_A  -8.9
 b_arm2_A  one_arm2  1
 b_arm2_A  need_A_carry  1
 b_arm2_A  need_A_manip  2
 b_arm2_B  time_arm2_B  -8.9
 b_arm2_B  one_arm2  1
 b_arm2_B  need_B_carry  1
 b_arm2_C  time_arm2_C  -5.7
 b_arm2_C  one_arm2  1
 b_arm2_C  need_C_carry  1
 b_arm2_C  need_C_manip  2
 b_arm3_A  time_arm3_A  -21.1
 b_arm3_A  one_arm3  1
 b_arm3_A  need_A_carry  1
 b_arm3_A  need_A_manip  2
 b_arm3_B  time_arm3_B  -9.5
 b_arm3_B  one_arm3  1
 b_arm3_B  need_B_carry  1
 b_arm3_C  time_arm3_C  -13.2
 b_arm3_C  one_arm3  1
 b_arm3_C  need_C_carry  1
 b_arm3_C  need_C_manip  2
 b_arm4_A  time_arm4_A  -12
 b_arm4_A  one_arm4  1
 b_arm4_A  need_A_carry  1
 b_arm4_A  need_A_manip  2
 b_arm4_B  time_arm4_B  -14.2
 b_arm4_B  one_arm4  1
 b_arm4_B  need_B_carry  1
 b_arm4_C  time_arm4_C  -17.6
 b_arm4_C  one_arm4  1
 b_arm4_C  need_C_carry  1
 b_arm4_C  need_C_manip  2
 MARKER1  'MARKER'  'INTEND'
RHS
 RHS  one_ugv1  1
 RHS  one_ugv2  1
 RHS  one_ugv3  1
 RHS  one_ugv4  1
 RHS  one_uav1  1
 RHS  one_uav2  1
 RHS  one_uav3  1
 RHS  one_uav4  1
 RHS  one_arm1  1
 RHS  one_arm2  1
 RHS  one_arm3  1
 RHS  one_arm4  1
 RHS  need_A_carry  3
 RHS  need_A_sense  2
 RHS  need_A_manip  2
 RHS  need_B_carry  2
 RHS  need_B_sense  3
 RHS  need_C_carry  1
 RHS  need_C_sense  1
 RHS  need_C_manip  2
BOUNDS
 UP  BND  b_ugv1_A  1
 UP  BND  b_ugv1_B  1
 UP  BND  b_ugv1_C  1
 UP  BND  b_ugv2_A  1
 UP  BND  b_ugv2_B  1
 UP  BND  b_ugv2_C  1
 UP  BND  b_ugv3_A  1
 UP  BND  b_ugv3_B  1
 UP  BND  b_ugv3_C  1
 UP  BND  b_ugv4_A  1
 UP  BND  b_ugv4_B  1
 UP  BND  b_ugv4_C  1
 UP  BND  b_uav1_A  1
 UP  BND  b_uav1_B  1
 UP  BND  b_uav1_C  1
 UP  BND  b_uav2_A  1
 UP  BND  b_uav2_B  1
 UP  BND  b_uav2_C  1
 UP  BND  b_uav3_A  1
 UP  BND  b_uav3_B  1
 UP  BND  b_uav3_C  1
 UP  BND  b_uav4_A  1
 UP  BND  b_uav4_B  1
 UP  BND  b_uav4_C  1
 UP  BND  b_arm1_A  1
 UP  BND  b_arm1_B  1
 UP  BND  b_arm1_C  1
 UP  BND  b_arm2_A  1
 UP  BND  b_arm2_B  1
 UP  BND  b_arm2_C  1
 UP  BND  b_arm3_A  1
 UP  BND  b_arm3_B  1
 UP  BND  b_arm3_C  1
 UP  BND  b_arm4_A  1
 UP  BND  b_arm4_B  1
 UP  BND  b_arm4_C  1
ENDATA
