smoke: false
seed_diff:
- settings: best
  mode: 1
  variant: physical
  completed: true
  f_m_per_j: 0.15888424249796557
  f_50_950_m_per_j: 0.15049208680974996
  error: null
- settings: best
  mode: 1
  variant: paper
  completed: true
  f_m_per_j: 0.2574041454602518
  f_50_950_m_per_j: 0.2438082842191519
  error: null
- settings: best
  mode: 1
  variant: sign
  completed: true
  f_m_per_j: 0.16981498173273787
  f_50_950_m_per_j: 0.15109920424453913
  error: null
- settings: best
  mode: 1
  variant: both
  completed: true
  f_m_per_j: 0.2871577459292176
  f_50_950_m_per_j: 0.25551116904014937
  error: null
- settings: best
  mode: 2
  variant: physical
  completed: true
  f_m_per_j: 0.204660781269523
  f_50_950_m_per_j: 0.20400346761517266
  error: null
- settings: best
  mode: 2
  variant: paper
  completed: true
  f_m_per_j: 0.3083660599347749
  f_50_950_m_per_j: 0.3073756609853798
  error: null
- settings: best
  mode: 2
  variant: sign
  completed: false
  f_m_per_j: .nan
  f_50_950_m_per_j: .nan
  error: "fmi2DoStep returned fmi2Error (last FMU message: [c0006-a2152e35] [Error] [logStatusError] fmi2DoStep: the step from t = 20530.0 with h = 5.0 failed: flight envelope left at t = 20530.2 s (phase 4 pump): depth = 1250.001 m exceeds envelope.max_depth = 1250 m; use fmi2SetFMUstate or fmi2Reset to continue)"
- settings: best
  mode: 2
  variant: both
  completed: false
  f_m_per_j: .nan
  f_50_950_m_per_j: .nan
  error: "fmi2DoStep returned fmi2Error (last FMU message: [c0007-a9fed51d] [Error] [logStatusError] fmi2DoStep: the step from t = 20530.0 with h = 5.0 failed: flight envelope left at t = 20530.2 s (phase 4 pump): depth = 1250.001 m exceeds envelope.max_depth = 1250 m; use fmi2SetFMUstate or fmi2Reset to continue)"
- settings: group-1
  mode: 1
  variant: physical
  completed: true
  f_m_per_j: 0.09870711261901914
  f_50_950_m_per_j: 0.09298774336898273
  error: null
- settings: group-1
  mode: 1
  variant: paper
  completed: true
  f_m_per_j: 0.1577788425161648
  f_50_950_m_per_j: 0.14863720681412773
  error: null
- settings: group-1
  mode: 1
  variant: sign
  completed: true
  f_m_per_j: 0.10538177371779579
  f_50_950_m_per_j: 0.08542009572613365
  error: null
- settings: group-1
  mode: 1
  variant: both
  completed: true
  f_m_per_j: 0.1762729928610477
  f_50_950_m_per_j: 0.1428842434830601
  error: null
- settings: group-1
  mode: 2
  variant: physical
  completed: true
  f_m_per_j: 0.06749247427046515
  f_50_950_m_per_j: 0.06325113161969156
  error: null
- settings: group-1
  mode: 2
  variant: paper
  completed: true
  f_m_per_j: 0.1130505827106664
  f_50_950_m_per_j: 0.10594624578077239
  error: null
- settings: group-1
  mode: 2
  variant: sign
  completed: true
  f_m_per_j: 0.0764218831521576
  f_50_950_m_per_j: 0.05918805929394928
  error: null
- settings: group-1
  mode: 2
  variant: both
  completed: true
  f_m_per_j: 0.1312846438148724
  f_50_950_m_per_j: 0.10167864153213585
  error: null
seed_diff_power_w: 0.2
seed_sign:
- 1.6969004104881387e-9
- 6.615241686865077
combined:
  cases: 180
  passed: 120
  failed_wing_cases:
  - 3
  - 4
  first_error: "fmi2ExitInitializationMode returned fmi2Error (last FMU message: [c0012-148979c4] [Error] [logStatusError] fmi2ExitInitializationMode: the parameters do not give a valid model: parameter `vehicle.wing_case` = 3 is not attainable: KMOU wing case 03 cannot be flown by the pitch autopilot with its shifter (travel ±0.08 m, speed 0.005 m/s): its trim at -35.0° has the open-loop eigenvalue +0.4687 1/s and none of the 16 best PID designs within the shifter's gain box is stable: with the best, its closed-loop eigenvalue is +0.0779 1/s; set autopilot.refuse_unstable = false to fly it anyway)"
  by_wing:
  - - 1
    - 0.03516314511616906
    - 6
  - - 2
    - 0.034690718131474556
    - 6
  - - 5
    - 0.035108753220619
    - 6
  - - 6
    - 0.03483768153369284
    - 6
  current_dv:
  - - along+0.1
    - 0.10000127908056018
  - - against-0.1
    - -0.10000014329180146
  - - sheared
    - 0.13276202450388652
  - - upwelling-0.01
    - -0.00036075036529434334
  max_abs_pitch_deg: 41.04800280547309
wing:
- case: 1
  dive_d_p1: 0.018520830306666188
  dive_d_m1: 0.01739696940093069
  surf_d_p1: -0.018469449131160935
  surf_d_m1: -0.017537191611505864
  travel: 0.03493416101243656
  dive_speed: 0.39999999610017994
  dive_glide_deg: -24.999999932325714
  dive_pitch_deg: -23.264878505647097
  surf_speed: 0.4000000091528732
  surf_glide_deg: 24.999999970501676
  stable_dive: true
  fmu_trim_mismatch: 2.0692699637114842e-10
  fast_d_p1_needed: 0.0872093501869095
  fast_d_m1_needed: 0.009650908142302354
  fast_saturated: false
  fast_speed: 1.0289976248654458
  fast_glide_deg: -34.999977655661944
  fast_error: null
  fast_pitch_range_deg:
  - -35.0
  - -33.87756436801426
  fast_stable: true
  equal_pitch_range_deg:
  - -35.0
  - -33.87756436801426
  equal_stable: true
  dive_error: null
  equal_speed: 1.0289976248654458
  equal_glide_deg: -34.999977655661944
  equal_depth: 354.3176221695192
  equal_x: 505.79564385041454
  equal_error: null
- case: 2
  dive_d_p1: 0.01895594060807899
  dive_d_m1: 0.021719028312921093
  surf_d_p1: -0.018885417505187213
  surf_d_m1: -0.021649934869266516
  travel: 0.04336896318218761
  dive_speed: .nan
  dive_glide_deg: .nan
  dive_pitch_deg: .nan
  surf_speed: .nan
  surf_glide_deg: .nan
  stable_dive: false
  fmu_trim_mismatch: 0.0
  fast_d_p1_needed: 0.08921934240838546
  fast_d_m1_needed: 0.030230264746429942
  fast_saturated: false
  fast_speed: 0.9909993480144039
  fast_glide_deg: -26.67980879914867
  fast_error: null
  fast_pitch_range_deg:
  - -42.82177169632156
  - -24.755163188459576
  fast_stable: false
  equal_pitch_range_deg:
  - -35.0
  - -5.291234406787341
  equal_stable: false
  dive_error: "fmi2ExitInitializationMode returned fmi2Error (last FMU message: [c0004-a846ad9a] [Error] [logStatusError] fmi2ExitInitializationMode: the parameters do not give a valid model: parameter `vehicle.wing_case` = 2 is not attainable: KMOU wing case 02: the steady glide holds the actuators, and its trim at -23.2° pitch is open-loop unstable (eigenvalue +0.0398 1/s); fly it under the pitch autopilot (CGSM/HGSM), or set autopilot.refuse_unstable = false to fly it anyway)"
  equal_speed: 0.7512453796684369
  equal_glide_deg: -23.828376363102404
  equal_depth: 138.03616123601236
  equal_x: 406.9458214073467
  equal_error: null
- case: 3
  dive_d_p1: 0.018743008180040734
  dive_d_m1: 0.024762531835690632
  surf_d_p1: -0.018717413677384477
  surf_d_m1: -0.024753878080803378
  travel: 0.04951640991649401
  dive_speed: .nan
  dive_glide_deg: .nan
  dive_pitch_deg: .nan
  surf_speed: .nan
  surf_glide_deg: .nan
  stable_dive: false
  fmu_trim_mismatch: 0.0
  fast_d_p1_needed: 0.08827810837198685
  fast_d_m1_needed: 0.04445095198421163
  fast_saturated: false
  fast_speed: 0.9383096575082133
  fast_glide_deg: -64.2984062063444
  fast_error: null
  fast_pitch_range_deg:
  - -67.73142129230071
  - 8.792683289242117
  fast_stable: false
  equal_pitch_range_deg:
  - -35.0
  - 23.85528160251874
  equal_stable: false
  dive_error: "fmi2ExitInitializationMode returned fmi2Error (last FMU message: [c0008-34937736] [Error] [logStatusError] fmi2ExitInitializationMode: the parameters do not give a valid model: parameter `vehicle.wing_case` = 3 is not attainable: KMOU wing case 03: the steady glide holds the actuators, and its trim at -23.2° pitch is open-loop unstable (eigenvalue +0.1739 1/s); fly it under the pitch autopilot (CGSM/HGSM), or set autopilot.refuse_unstable = false to fly it anyway)"
  equal_speed: 0.33185250382567455
  equal_glide_deg: -5.171485477261539
  equal_depth: 51.820161998558035
  equal_x: 191.03392599996886
  equal_error: null
- case: 4
  dive_d_p1: 0.019004245091669817
  dive_d_m1: 0.028282258514394434
  surf_d_p1: -0.018972985802249126
  surf_d_m1: -0.028328628024524332
  travel: 0.05661088653891877
  dive_speed: .nan
  dive_glide_deg: .nan
  dive_pitch_deg: .nan
  surf_speed: .nan
  surf_glide_deg: .nan
  stable_dive: false
  fmu_trim_mismatch: 0.0
  fast_d_p1_needed: 0.08944267991556538
  fast_d_m1_needed: 0.06101390006987557
  fast_saturated: false
  fast_speed: 1.0729791777767037
  fast_glide_deg: -43.69383754143551
  fast_error: null
  fast_pitch_range_deg:
  - -69.07957396945592
  - 11.686080476790814
  fast_stable: false
  equal_pitch_range_deg:
  - -35.0
  - 27.25969205606227
  equal_stable: false
  dive_error: "fmi2ExitInitializationMode returned fmi2Error (last FMU message: [c0012-ad600dbd] [Error] [logStatusError] fmi2ExitInitializationMode: the parameters do not give a valid model: parameter `vehicle.wing_case` = 4 is not attainable: KMOU wing case 04: the steady glide holds the actuators, and its trim at -23.2° pitch is open-loop unstable (eigenvalue +0.1648 1/s); fly it under the pitch autopilot (CGSM/HGSM), or set autopilot.refuse_unstable = false to fly it anyway)"
  equal_speed: 0.1601924470041771
  equal_glide_deg: -31.804889376049385
  equal_depth: 56.47880058844344
  equal_x: 95.67016792420924
  equal_error: null
- case: 5
  dive_d_p1: 0.01883536306111799
  dive_d_m1: 0.00948501552063887
  surf_d_p1: -0.01875657058047366
  surf_d_m1: -0.00968168761901926
  travel: 0.019166703139658132
  dive_speed: 0.39999996975423496
  dive_glide_deg: -25.00000026032938
  dive_pitch_deg: -23.25024802834843
  surf_speed: 0.3999999935996364
  surf_glide_deg: 24.999999975574198
  stable_dive: true
  fmu_trim_mismatch: 2.2972530752674025e-9
  fast_d_p1_needed: 0.08872513815849005
  fast_d_m1_needed: -0.02773404012141916
  fast_saturated: false
  fast_speed: 1.0289985445536958
  fast_glide_deg: -34.99995268317063
  fast_error: null
  fast_pitch_range_deg:
  - -35.0
  - -33.86418926990899
  fast_stable: true
  equal_pitch_range_deg:
  - -53.58981310954899
  - -35.0
  equal_stable: true
  dive_error: null
  equal_speed: 1.2245395055230206
  equal_glide_deg: -54.16737835606369
  equal_depth: 586.3551672949822
  equal_x: 433.60368535930127
  equal_error: null
- case: 6
  dive_d_p1: 0.018773543986772983
  dive_d_m1: 0.003446952785942675
  surf_d_p1: -0.018624989182453623
  surf_d_m1: -0.003744714265308157
  travel: 0.007191667051250832
  dive_speed: 0.3999999564158884
  dive_glide_deg: -24.9999998726367
  dive_pitch_deg: -23.21817671576598
  surf_speed: 0.40000000916848444
  surf_glide_deg: 25.000000045107644
  stable_dive: true
  fmu_trim_mismatch: 3.743780084553006e-9
  fast_d_p1_needed: 0.0882925411902367
  fast_d_m1_needed: -0.0558168467999399
  fast_saturated: false
  fast_speed: 1.0290062249099325
  fast_glide_deg: -35.000255138153484
  fast_error: null
  fast_pitch_range_deg:
  - -35.0
  - -33.83711364165838
  fast_stable: true
  equal_pitch_range_deg:
  - -61.99635829966022
  - -35.0
  equal_stable: true
  dive_error: null
  equal_speed: 1.2864807212139726
  equal_glide_deg: -62.44496348232532
  equal_depth: 664.4528828015286
  equal_x: 369.8181056798643
  equal_error: null
- case: 7
  dive_d_p1: 0.01872048297209525
  dive_d_m1: 0.016822492812946684
  surf_d_p1: -0.018691437916120605
  surf_d_m1: -0.016915606431160825
  travel: 0.033738099244107506
  dive_speed: 0.39999996966599
  dive_glide_deg: -25.000000163302946
  dive_pitch_deg: -23.208424974092857
  surf_speed: 0.40000002310526916
  surf_glide_deg: 25.000000093182276
  stable_dive: true
  fmu_trim_mismatch: 9.686003527020759e-10
  fast_d_p1_needed: 0.08816407409669295
  fast_d_m1_needed: 0.00710791630907066
  fast_saturated: false
  fast_speed: 1.0290001173787966
  fast_glide_deg: -35.00003975182495
  fast_error: null
  fast_pitch_range_deg:
  - -35.0
  - -33.843911240068856
  fast_stable: true
  equal_pitch_range_deg:
  - -35.44151296425543
  - -35.0
  equal_stable: true
  dive_error: null
  equal_speed: 1.0440428024377069
  equal_glide_deg: -36.53181852548909
  equal_depth: 372.7989534713055
  equal_x: 503.3233804434229
  equal_error: null
- case: 8
  dive_d_p1: 0.018479323386894713
  dive_d_m1: 0.01629677241444568
  surf_d_p1: -0.018422546405469743
  surf_d_m1: -0.016376304651126463
  travel: 0.03267307706557214
  dive_speed: 0.3999999651342037
  dive_glide_deg: -25.00000020606097
  dive_pitch_deg: -23.21481746421313
  surf_speed: 0.40000003887723945
  surf_glide_deg: 24.999999983147667
  stable_dive: true
  fmu_trim_mismatch: 1.2343318589458363e-9
  fast_d_p1_needed: 0.08701808521056059
  fast_d_m1_needed: 0.004782314576852211
  fast_saturated: false
  fast_speed: 1.0289960572987844
  fast_glide_deg: -34.99975145004513
  fast_error: null
  fast_pitch_range_deg:
  - -35.0
  - -33.8441887741375
  fast_stable: true
  equal_pitch_range_deg:
  - -37.364041093434025
  - -35.0
  equal_stable: true
  dive_error: null
  equal_speed: 1.074865914681161
  equal_glide_deg: -38.38223267067975
  equal_depth: 399.88632204142823
  equal_x: 505.45937271443177
  equal_error: null
table3:
- group: group1
  cycle_time_s: 14700.525484443788
  range_m: 5279.24514402703
  f_m_per_j: 0.11921229305776905
  energy_j: 44284.402292880666
- group: group2
  cycle_time_s: 20883.34138844924
  range_m: 5763.221361431695
  f_m_per_j: 0.12343767494495807
  energy_j: 46689.32207287253
power:
- mode: 1
  power_w: 0.2
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 53483.90430078873
  f_m_per_j: 0.09870718321688385
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 2939.0000000000027
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 0.6
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 59364.17359765516
  f_m_per_j: 0.08892982452266061
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 8817.000000001499
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 1.0
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 65244.44289451865
  f_m_per_j: 0.08091486886488164
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 14695.000000000064
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 1.4
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 71124.71219138363
  f_m_per_j: 0.07422519372404275
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 20573.000000000102
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 1.8
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 77004.98148823273
  f_m_per_j: 0.06855719511833096
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 26450.999999984273
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 2.2
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 82885.25078511359
  f_m_per_j: 0.06369342544017978
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 32329.000000000193
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 2.6
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 88765.5200819664
  f_m_per_j: 0.0594740563238672
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 38206.99999998806
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 3.0
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 94645.78937882224
  f_m_per_j: 0.0557789794519217
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 44084.99999997899
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 1
  power_w: 3.4
  cycle_time_s: 14700.673242162335
  range_m: 5279.245540972235
  energy_j: 100526.05867570844
  f_m_per_j: 0.052516189439026875
  split_j:
  - 48575.82340867606
  - 383.3333337399554
  - 283.2653316381989
  - 49963.00000000022
  - 1203.984359349122
  mean_speed_m_s: 0.35911590265342885
  kind: 1
  error: null
- mode: 2
  power_w: 0.2
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 52787.809074920624
  f_m_per_j: 0.06749247546055231
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 1530.000000000007
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 0.6
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 55849.18613655366
  f_m_per_j: 0.06379287067665142
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 4589.999999999978
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 1.0
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 58910.56319818671
  f_m_per_j: 0.06047777707742344
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 7649.99999999998
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 1.4
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 61971.94025981978
  f_m_per_j: 0.057490210790049616
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 10709.999999999989
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 1.8
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 65033.317321452836
  f_m_per_j: 0.05478391777240819
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 13769.999999999975
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 2.2
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 68094.69438308579
  f_m_per_j: 0.05232096187350491
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 16829.999999999876
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 2.6
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 71156.07144471888
  f_m_per_j: 0.050069935513139215
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 19889.999999999884
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 3.0
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 74217.44850635191
  f_m_per_j: 0.048004613204945736
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 22949.99999999985
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
- mode: 2
  power_w: 3.4
  cycle_time_s: 7653.442654082655
  range_m: 3562.779908605401
  energy_j: 77278.82556798506
  f_m_per_j: 0.04610292512107461
  split_j:
  - 50625.757842370025
  - 355.51150832789506
  - 247.27219055217603
  - 26009.99999999995
  - 0.0
  mean_speed_m_s: 0.4655133734757744
  kind: 3
  error: null
optima:
- mode: 1
  power_w: 0.2
  x:
  - 0.0006884090423583984
  - 0.00076
  - -0.14
  - 0.14
  f: 0.15888424249796557
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 36744.9312972677
  range_m: 7687.608427774383
  speed_m_s: 0.20921547969654314
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
  - autopilot.dive_pitch (max)
  - autopilot.climb_pitch (min)
- mode: 1
  power_w: 0.6
  x:
  - 0.0007751735229492187
  - 0.00076
  - -0.1623066406249999
  - 0.14
  f: 0.12564982642983683
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 27659.754909789313
  range_m: 7551.517489462822
  speed_m_s: 0.2730146204871178
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
  - autopilot.climb_pitch (min)
- mode: 1
  power_w: 1.0
  x:
  - 0.0008240526494979859
  - 0.00076
  - -0.1634135146141053
  - 0.14
  f: 0.10665313736802735
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 25926.38647182408
  range_m: 7554.068700198296
  speed_m_s: 0.29136604549221706
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
  - autopilot.climb_pitch (min)
- mode: 1
  power_w: 1.4
  x:
  - 0.0009133317146301262
  - 0.00076
  - -0.17479917335510242
  - 0.14104628321315563
  f: 0.09363170842079818
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 23184.480901933144
  range_m: 7484.159948905359
  speed_m_s: 0.3228090368105383
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 1
  power_w: 1.8
  x:
  - 0.0009248233666419982
  - 0.00076
  - -0.1933251879215241
  - 0.14837213865348273
  f: 0.08409464642590897
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 21620.68030569929
  range_m: 7292.241009164531
  speed_m_s: 0.33728083048535107
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 1
  power_w: 2.2
  x:
  - 0.0009614212875366209
  - 0.00076
  - -0.2050461601257329
  - 0.15171680808067323
  f: 0.07665268608324977
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 20402.37299132489
  range_m: 7186.00014072836
  speed_m_s: 0.3522139382406083
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 1
  power_w: 2.6
  x:
  - 0.0010348141021728513
  - 0.00076
  - -0.2092933731079103
  - 0.1589970162255424
  f: 0.07063364609055252
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 19189.19736993649
  range_m: 7125.616745612933
  speed_m_s: 0.37133479885805754
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 1
  power_w: 3.0
  x:
  - 0.0010660274963378907
  - 0.00076
  - -0.2157661285400389
  - 0.16369385174342563
  f: 0.06567970994069731
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 18481.209149881786
  range_m: 7050.470483938933
  speed_m_s: 0.3814940043565294
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 1
  power_w: 3.4
  x:
  - 0.0010862952313050627
  - 0.00076
  - -0.23042125657573342
  - 0.17330336839284943
  f: 0.061496282692360654
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 17404.109278384916
  range_m: 6867.25293606825
  speed_m_s: 0.39457652363726853
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 2
  power_w: 0.2
  x:
  - 0.00029
  - 0.00039
  - -0.14
  - 0.14
  f: 0.204660781269523
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 23908.369671698667
  range_m: 4873.523028300262
  speed_m_s: 0.2038417129742332
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.dive_ballast (min)
  - engine.climb_ballast (min)
  - autopilot.dive_pitch (max)
  - autopilot.climb_pitch (min)
- mode: 2
  power_w: 0.6
  x:
  - 0.00029
  - 0.00039
  - -0.1740224121093749
  - 0.14
  f: 0.1470307848177159
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 21776.064880520422
  range_m: 4720.264322101701
  speed_m_s: 0.21676388034296176
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.dive_ballast (min)
  - engine.climb_ballast (min)
  - autopilot.climb_pitch (min)
- mode: 2
  power_w: 1.0
  x:
  - 0.00029
  - 0.00039
  - -0.23891453933715784
  - 0.15307324273245676
  f: 0.11706782857156531
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 18069.589049944305
  range_m: 4330.118650584242
  speed_m_s: 0.23963570165407763
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.dive_ballast (min)
  - engine.climb_ballast (min)
- mode: 2
  power_w: 1.4
  x:
  - 0.0003354605257511141
  - 0.00039
  - -0.23561620545387263
  - 0.17135920556528228
  f: 0.09862270118861682
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 16518.625545858675
  range_m: 4271.45879587827
  speed_m_s: 0.25858439517379533
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 2
  power_w: 1.8
  x:
  - 0.000383422763824463
  - 0.0003956060552597046
  - -0.2453663177490233
  - 0.18819051633562361
  f: 0.08570331793177044
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 14850.49782632304
  range_m: 4149.657337644227
  speed_m_s: 0.27942883707836447
  stopped: budget (400 evaluations)
  at_bounds: []
- mode: 2
  power_w: 2.2
  x:
  - 0.0004037402610778808
  - 0.00039
  - -0.24458882331848125
  - 0.19628727476937427
  f: 0.07648811710520276
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 14414.864556922686
  range_m: 4116.47063785644
  speed_m_s: 0.28557123250107264
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 2
  power_w: 2.6
  x:
  - 0.0004250441923141477
  - 0.00039
  - -0.2586811677932738
  - 0.21682280883789068
  f: 0.0692704095005947
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 13175.602255167958
  range_m: 3945.979814316691
  speed_m_s: 0.2994914189041288
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 2
  power_w: 3.0
  x:
  - 0.0004488354393392802
  - 0.00039
  - -0.2649241310954096
  - 0.22635031280985898
  f: 0.06347431448136755
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 12552.184662314363
  range_m: 3874.8409479235343
  speed_m_s: 0.30869852955215316
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
- mode: 2
  power_w: 3.4
  x:
  - 0.000469812351614237
  - 0.000390191219329834
  - -0.2716468766927718
  - 0.23753752157943592
  f: 0.058712224605668474
  evaluations: 401
  converged: false
  feasible: true
  cycle_time_s: 11946.25379506982
  range_m: 3793.667351195969
  speed_m_s: 0.3175612552917303
  stopped: budget (400 evaluations)
  at_bounds:
  - engine.climb_ballast (min)
optimizer_speed:
- strategy: CGSM
  optimisations: 9
  evaluations: 3609
- strategy: HGSM
  optimisations: 9
  evaluations: 3609
currents:
- profile: none
  glide_deg: 13.863602613333311
  horizontal_m_s: 0.34113659709532307
  sink_m_s: 0.0841928283444573
  range_m: 682.2731941906462
- profile: none
  glide_deg: 14.959462465584872
  horizontal_m_s: 0.37972081813068803
  sink_m_s: 0.10145799476585289
  range_m: 759.4416362613377
- profile: none
  glide_deg: 16.439575807669435
  horizontal_m_s: 0.41345604060275637
  sink_m_s: 0.12199711710442804
  range_m: 826.9120812054695
- profile: none
  glide_deg: 18.147112891953178
  horizontal_m_s: 0.44287719150702204
  sink_m_s: 0.1451577587652178
  range_m: 885.7543830140432
- profile: none
  glide_deg: 19.998669522482256
  horizontal_m_s: 0.46839413030335597
  sink_m_s: 0.17046920387861011
  range_m: 936.7882606067626
- profile: none
  glide_deg: 22.947173391038152
  horizontal_m_s: 0.4999888585738429
  sink_m_s: 0.21168884222620288
  range_m: 999.9777171477413
- profile: none
  glide_deg: 26.026147490108702
  horizontal_m_s: 0.5241793912539485
  sink_m_s: 0.2559555567713686
  range_m: 1048.3587825078978
- profile: none
  glide_deg: 30.25559728772235
  horizontal_m_s: 0.5457344084205289
  sink_m_s: 0.31833434984832853
  range_m: 1091.468816841097
- profile: none
  glide_deg: 34.574146709441
  horizontal_m_s: 0.5557933213168683
  sink_m_s: 0.38304610798489475
  range_m: 1111.5866426337889
- profile: none
  glide_deg: 40.05018124984486
  horizontal_m_s: 0.553162883632682
  sink_m_s: 0.46498496810668977
  range_m: 1106.325767265367
- profile: none
  glide_deg: 46.69269424131716
  horizontal_m_s: 0.5292031162607012
  sink_m_s: 0.561433259713743
  range_m: 1058.4062325213993
- profile: none
  glide_deg: 55.06172780859164
  horizontal_m_s: 0.47036460669926305
  sink_m_s: 0.6732929672477082
  range_m: 940.72921339851
- profile: along+0.1
  glide_deg: 13.863602613333311
  horizontal_m_s: 0.44113659709530767
  sink_m_s: 0.0841928283444573
  range_m: 882.2731941906671
- profile: along+0.1
  glide_deg: 14.959462465584872
  horizontal_m_s: 0.47972081813067097
  sink_m_s: 0.10145799476585289
  range_m: 959.4416362613421
- profile: along+0.1
  glide_deg: 16.439575807669435
  horizontal_m_s: 0.5134560406027622
  sink_m_s: 0.12199711710442804
  range_m: 1026.9120812054687
- profile: along+0.1
  glide_deg: 18.147112891953178
  horizontal_m_s: 0.5428771915070322
  sink_m_s: 0.1451577587652178
  range_m: 1085.7543830140087
- profile: along+0.1
  glide_deg: 19.998669522482256
  horizontal_m_s: 0.5683941303033667
  sink_m_s: 0.17046920387861011
  range_m: 1136.7882606067205
- profile: along+0.1
  glide_deg: 22.947173391038152
  horizontal_m_s: 0.599988858573852
  sink_m_s: 0.21168884222620288
  range_m: 1199.9777171477037
- profile: along+0.1
  glide_deg: 26.026147490108702
  horizontal_m_s: 0.6241793912539599
  sink_m_s: 0.2559555567713686
  range_m: 1248.358782507917
- profile: along+0.1
  glide_deg: 30.25559728772235
  horizontal_m_s: 0.6457344084205254
  sink_m_s: 0.31833434984832853
  range_m: 1291.468816841051
- profile: along+0.1
  glide_deg: 34.574146709441
  horizontal_m_s: 0.6557933213168783
  sink_m_s: 0.38304610798489475
  range_m: 1311.5866426337589
- profile: along+0.1
  glide_deg: 40.05018124984486
  horizontal_m_s: 0.6531628836326749
  sink_m_s: 0.46498496810668977
  range_m: 1306.3257672653592
- profile: along+0.1
  glide_deg: 46.69269424131716
  horizontal_m_s: 0.6292031162607042
  sink_m_s: 0.561433259713743
  range_m: 1258.4062325214502
- profile: along+0.1
  glide_deg: 55.06172780859164
  horizontal_m_s: 0.5703646066992734
  sink_m_s: 0.6732929672477082
  range_m: 1140.7292133985463
- profile: against-0.1
  glide_deg: 13.863602613333311
  horizontal_m_s: 0.24113659709531168
  sink_m_s: 0.0841928283444573
  range_m: 482.273194190623
- profile: against-0.1
  glide_deg: 14.959462465584872
  horizontal_m_s: 0.27972081813067506
  sink_m_s: 0.10145799476585289
  range_m: 559.4416362613516
- profile: against-0.1
  glide_deg: 16.439575807669435
  horizontal_m_s: 0.31345604060276866
  sink_m_s: 0.12199711710442804
  range_m: 626.9120812055145
- profile: against-0.1
  glide_deg: 18.147112891953178
  horizontal_m_s: 0.3428771915070164
  sink_m_s: 0.1451577587652178
  range_m: 685.7543830140456
- profile: against-0.1
  glide_deg: 19.998669522482256
  horizontal_m_s: 0.36839413030337026
  sink_m_s: 0.17046920387861011
  range_m: 736.7882606067748
- profile: against-0.1
  glide_deg: 22.947173391038152
  horizontal_m_s: 0.3999888585738595
  sink_m_s: 0.21168884222620288
  range_m: 799.9777171477223
- profile: against-0.1
  glide_deg: 26.026147490108702
  horizontal_m_s: 0.4241793912539589
  sink_m_s: 0.2559555567713686
  range_m: 848.358782507966
- profile: against-0.1
  glide_deg: 30.25559728772235
  horizontal_m_s: 0.4457344084205365
  sink_m_s: 0.31833434984832853
  range_m: 891.4688168410728
- profile: against-0.1
  glide_deg: 34.574146709441
  horizontal_m_s: 0.4557933213168864
  sink_m_s: 0.38304610798489475
  range_m: 911.5866426338114
- profile: against-0.1
  glide_deg: 40.05018124984486
  horizontal_m_s: 0.45316288363267165
  sink_m_s: 0.46498496810668977
  range_m: 906.3257672653443
- profile: against-0.1
  glide_deg: 46.69269424131716
  horizontal_m_s: 0.4292031162606942
  sink_m_s: 0.561433259713743
  range_m: 858.4062325214052
- profile: against-0.1
  glide_deg: 55.06172780859164
  horizontal_m_s: 0.3703646066992564
  sink_m_s: 0.6732929672477082
  range_m: 740.7292133985478
- profile: sheared
  glide_deg: 13.938666415933353
  horizontal_m_s: 0.4981470738831286
  sink_m_s: 0.08589679491928875
  range_m: 996.2990517328295
- profile: sheared
  glide_deg: 15.106210028171002
  horizontal_m_s: 0.5276614899157845
  sink_m_s: 0.10379494559994996
  range_m: 1055.327769635462
- profile: sheared
  glide_deg: 16.637236257510686
  horizontal_m_s: 0.5506434382249997
  sink_m_s: 0.12491455996799149
  range_m: 1101.2914817735855
- profile: sheared
  glide_deg: 18.382511831345752
  horizontal_m_s: 0.5679707885221921
  sink_m_s: 0.14860230324401502
  range_m: 1135.9459431410448
- profile: sheared
  glide_deg: 20.262691098330546
  horizontal_m_s: 0.5802995108620272
  sink_m_s: 0.17438573130869994
  range_m: 1160.6031033385275
- profile: sheared
  glide_deg: 22.9475307575877
  horizontal_m_s: 0.5912256924773533
  sink_m_s: 0.21582445910752723
  range_m: 1182.4388541864905
- profile: sheared
  glide_deg: 26.02614751536582
  horizontal_m_s: 0.5993595053242156
  sink_m_s: 0.25973684010070625
  range_m: 1198.6743546707485
- profile: sheared
  glide_deg: 30.25559728772979
  horizontal_m_s: 0.6058533124580817
  sink_m_s: 0.32163049659509063
  range_m: 1211.6318395921492
- profile: sheared
  glide_deg: 34.5741467094411
  horizontal_m_s: 0.6054700622037106
  sink_m_s: 0.38587421920667103
  range_m: 1210.8444817695338
- profile: sheared
  glide_deg: 40.05018124984496
  horizontal_m_s: 0.5938066386550035
  sink_m_s: 0.46727313447722874
  range_m: 1187.4995283994688
- profile: sheared
  glide_deg: 46.69269424131724
  horizontal_m_s: 0.5626411596804451
  sink_m_s: 0.5631527899382828
  range_m: 1125.1541184303392
- profile: sheared
  glide_deg: 55.061727808591726
  horizontal_m_s: 0.49811900445801843
  sink_m_s: 0.6744294334735447
  range_m: 996.0985158809539
- profile: upwelling-0.01
  glide_deg: 13.863602613333311
  horizontal_m_s: 0.34113659709532307
  sink_m_s: 0.0741928283444593
  range_m: 682.2731941906462
- profile: upwelling-0.01
  glide_deg: 14.959462465584872
  horizontal_m_s: 0.37972081813068803
  sink_m_s: 0.09145799476585618
  range_m: 759.4416362613377
- profile: upwelling-0.01
  glide_deg: 16.439575807669435
  horizontal_m_s: 0.41345604060275637
  sink_m_s: 0.11199711710442671
  range_m: 826.9120812054695
- profile: upwelling-0.01
  glide_deg: 18.147112891953178
  horizontal_m_s: 0.44287719150702204
  sink_m_s: 0.13515775876521727
  range_m: 885.7543830140432
- profile: upwelling-0.01
  glide_deg: 19.998669522482256
  horizontal_m_s: 0.46839413030335597
  sink_m_s: 0.160469203878609
  range_m: 936.7882606067626
- profile: upwelling-0.01
  glide_deg: 22.947173391038152
  horizontal_m_s: 0.4999888585738429
  sink_m_s: 0.20168884222619857
  range_m: 999.9777171477413
- profile: upwelling-0.01
  glide_deg: 26.026147490108702
  horizontal_m_s: 0.5241793912539485
  sink_m_s: 0.24595555677137182
  range_m: 1048.3587825078978
- profile: upwelling-0.01
  glide_deg: 30.25559728772235
  horizontal_m_s: 0.5457344084205289
  sink_m_s: 0.3083343498483358
  range_m: 1091.468816841097
- profile: upwelling-0.01
  glide_deg: 34.574146709441
  horizontal_m_s: 0.5557933213168683
  sink_m_s: 0.3730461079848818
  range_m: 1111.5866426337889
- profile: upwelling-0.01
  glide_deg: 40.05018124984486
  horizontal_m_s: 0.553162883632682
  sink_m_s: 0.4549849681066705
  range_m: 1106.325767265367
- profile: upwelling-0.01
  glide_deg: 46.69269424131716
  horizontal_m_s: 0.5292031162607012
  sink_m_s: 0.5514332597137419
  range_m: 1058.4062325213993
- profile: upwelling-0.01
  glide_deg: 55.06172780859164
  horizontal_m_s: 0.47036460669926305
  sink_m_s: 0.6632929672476937
  range_m: 940.72921339851
waypoints:
- case: still
  speed_m_s: 0.0
  direction_deg: 0.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 36330.0
  energy_j: 410856.16046081623
  range_per_energy_m_per_j: 0.029207302104319918
  max_cross_track_m: 228.46359419428472
  worst_miss_m: 148.42280997013236
  fixes: 12.0
  pitch_deg:
  - -19.857755686465616
  - 18.107405384512568
  depth_max_m: 172.29714403867584
- case: still
  speed_m_s: 0.0
  direction_deg: 0.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 36330.0
  energy_j: 410775.0219858181
  range_per_energy_m_per_j: 0.029213071286535764
  max_cross_track_m: 231.30473947601516
  worst_miss_m: 149.83788277048012
  fixes: 12.0
  pitch_deg:
  - -20.174185707845687
  - 18.1060566866265
  depth_max_m: 172.26802920264083
- case: still
  speed_m_s: 0.0
  direction_deg: 0.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 34950.0
  energy_j: 605973.7485950863
  range_per_energy_m_per_j: 0.019802838040131738
  max_cross_track_m: 235.51210849616447
  worst_miss_m: 169.8572422709117
  fixes: 5.0
  pitch_deg:
  - -22.306539204697263
  - 18.04191277739139
  depth_max_m: 193.0259133875851
- case: still
  speed_m_s: 0.0
  direction_deg: 0.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 34950.0
  energy_j: 605914.6661699524
  range_per_energy_m_per_j: 0.019804769004607873
  max_cross_track_m: 245.0198371793039
  worst_miss_m: 159.38039496229555
  fixes: 5.0
  pitch_deg:
  - -22.306539204697263
  - 18.041818400921777
  depth_max_m: 193.0391363378113
- case: v0.05-d000
  speed_m_s: 0.05
  direction_deg: 0.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39120.0
  energy_j: 442646.42218099465
  range_per_energy_m_per_j: 0.027109673542313858
  max_cross_track_m: 332.15623702670746
  worst_miss_m: 153.95760323267996
  fixes: 13.0
  pitch_deg:
  - -20.091727752776187
  - 18.117451518768846
  depth_max_m: 172.2204636389056
- case: v0.05-d000
  speed_m_s: 0.05
  direction_deg: 0.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39090.0
  energy_j: 443229.54589855764
  range_per_energy_m_per_j: 0.027074007387464308
  max_cross_track_m: 449.6359719932866
  worst_miss_m: 278.1501036316057
  fixes: 13.0
  pitch_deg:
  - -20.855317916085752
  - 18.07284458529205
  depth_max_m: 172.32493235245897
- case: v0.05-d000
  speed_m_s: 0.05
  direction_deg: 0.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 36210.0
  energy_j: 633006.8111631819
  range_per_energy_m_per_j: 0.018957141990225027
  max_cross_track_m: 251.21716490482686
  worst_miss_m: 170.1241766363927
  fixes: 5.0
  pitch_deg:
  - -22.306539252437783
  - 18.130978724318087
  depth_max_m: 192.8222262862716
- case: v0.05-d000
  speed_m_s: 0.05
  direction_deg: 0.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 36150.0
  energy_j: 632906.6111429133
  range_per_energy_m_per_j: 0.018960143232396007
  max_cross_track_m: 469.1122258354407
  worst_miss_m: 472.05447097306285
  fixes: 5.0
  pitch_deg:
  - -22.306539252437783
  - 18.197963158528438
  depth_max_m: 192.92339246066788
- case: v0.05-d045
  speed_m_s: 0.05
  direction_deg: 45.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39090.0
  energy_j: 442761.85524951294
  range_per_energy_m_per_j: 0.027102605741042323
  max_cross_track_m: 377.4614440289615
  worst_miss_m: 152.9764407880174
  fixes: 13.0
  pitch_deg:
  - -20.01923408713298
  - 18.087073676053592
  depth_max_m: 172.28113729753733
- case: v0.05-d045
  speed_m_s: 0.05
  direction_deg: 45.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39060.0
  energy_j: 443321.58360017795
  range_per_energy_m_per_j: 0.0270683865706447
  max_cross_track_m: 445.9675769669443
  worst_miss_m: 254.25755128304777
  fixes: 13.0
  pitch_deg:
  - -21.047287294427058
  - 18.074874359257326
  depth_max_m: 172.33068943380704
- case: v0.05-d045
  speed_m_s: 0.05
  direction_deg: 45.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 37380.0
  energy_j: 658617.329192521
  range_per_energy_m_per_j: 0.0182199882513147
  max_cross_track_m: 636.5552986779162
  worst_miss_m: 170.21022168222146
  fixes: 5.0
  pitch_deg:
  - -22.30653923869909
  - 18.1211024565611
  depth_max_m: 192.98941756444106
- case: v0.05-d045
  speed_m_s: 0.05
  direction_deg: 45.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 37410.0
  energy_j: 660365.4831388461
  range_per_energy_m_per_j: 0.018171755348207565
  max_cross_track_m: 579.5592795539055
  worst_miss_m: 450.5504470208992
  fixes: 5.0
  pitch_deg:
  - -22.30653923869909
  - 18.04065046901504
  depth_max_m: 193.0028129416725
- case: v0.05-d090
  speed_m_s: 0.05
  direction_deg: 90.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39150.0
  energy_j: 442635.84802080604
  range_per_energy_m_per_j: 0.027110321167290414
  max_cross_track_m: 250.71960006383233
  worst_miss_m: 151.04843748282778
  fixes: 13.0
  pitch_deg:
  - -20.30820024475426
  - 18.029468934085788
  depth_max_m: 172.32988864964517
- case: v0.05-d090
  speed_m_s: 0.05
  direction_deg: 90.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39060.0
  energy_j: 443082.9238958684
  range_per_energy_m_per_j: 0.027082966534770346
  max_cross_track_m: 428.34918490639166
  worst_miss_m: 222.7515069315122
  fixes: 13.0
  pitch_deg:
  - -21.507845113613918
  - 18.203054721381417
  depth_max_m: 172.21580339438898
- case: v0.05-d090
  speed_m_s: 0.05
  direction_deg: 90.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 37410.0
  energy_j: 659634.8356254371
  range_per_energy_m_per_j: 0.018191883375325565
  max_cross_track_m: 509.4369276706616
  worst_miss_m: 171.0157540456724
  fixes: 5.0
  pitch_deg:
  - -22.306539204697263
  - 18.1655779125957
  depth_max_m: 192.98752247340724
- case: v0.05-d090
  speed_m_s: 0.05
  direction_deg: 90.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 37350.0
  energy_j: 658868.6422309397
  range_per_energy_m_per_j: 0.018213038579841665
  max_cross_track_m: 508.0534124969349
  worst_miss_m: 384.5414698377717
  fixes: 5.0
  pitch_deg:
  - -22.306539204697263
  - 18.138030213384873
  depth_max_m: 193.05271015398682
- case: v0.05-d135
  speed_m_s: 0.05
  direction_deg: 135.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39090.0
  energy_j: 442708.5838286655
  range_per_energy_m_per_j: 0.02710586701577074
  max_cross_track_m: 329.1553279406421
  worst_miss_m: 150.37518322005607
  fixes: 13.0
  pitch_deg:
  - -20.333617345428163
  - 18.13909217779332
  depth_max_m: 171.87146326455021
- case: v0.05-d135
  speed_m_s: 0.05
  direction_deg: 135.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39030.0
  energy_j: 443256.82719508314
  range_per_energy_m_per_j: 0.02707234105323468
  max_cross_track_m: 412.58325343909064
  worst_miss_m: 208.9422143512786
  fixes: 13.0
  pitch_deg:
  - -20.093276353646022
  - 18.117487057010756
  depth_max_m: 172.28064729419233
- case: v0.05-d135
  speed_m_s: 0.05
  direction_deg: 135.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 36120.0
  energy_j: 633151.2117270135
  range_per_energy_m_per_j: 0.018952818501710243
  max_cross_track_m: 323.7768837489525
  worst_miss_m: 171.69549126943235
  fixes: 5.0
  pitch_deg:
  - -22.306539171975054
  - 18.080807363790996
  depth_max_m: 192.90394383166978
- case: v0.05-d135
  speed_m_s: 0.05
  direction_deg: 135.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 37350.0
  energy_j: 659815.4266734322
  range_per_energy_m_per_j: 0.018186904268819495
  max_cross_track_m: 520.0673994340668
  worst_miss_m: 323.8352717846487
  fixes: 5.0
  pitch_deg:
  - -22.306539171975054
  - 18.174488161822016
  depth_max_m: 193.05204618935934
- case: v0.05-d180
  speed_m_s: 0.05
  direction_deg: 180.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39090.0
  energy_j: 442620.74875306734
  range_per_energy_m_per_j: 0.027111245990627187
  max_cross_track_m: 356.11741634964017
  worst_miss_m: 151.78541034318366
  fixes: 13.0
  pitch_deg:
  - -20.84209088707354
  - 18.141955400156338
  depth_max_m: 172.30438797080183
- case: v0.05-d180
  speed_m_s: 0.05
  direction_deg: 180.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39060.0
  energy_j: 443087.07633479504
  range_per_energy_m_per_j: 0.02708271272379166
  max_cross_track_m: 463.1313842803839
  worst_miss_m: 220.9638667053962
  fixes: 13.0
  pitch_deg:
  - -21.52812853858446
  - 18.052895097822056
  depth_max_m: 172.32974295653258
- case: v0.05-d180
  speed_m_s: 0.05
  direction_deg: 180.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 36150.0
  energy_j: 632752.5453171917
  range_per_energy_m_per_j: 0.01896475974503514
  max_cross_track_m: 264.1104143836483
  worst_miss_m: 174.11542323552698
  fixes: 5.0
  pitch_deg:
  - -22.30653915765337
  - 18.200914041415515
  depth_max_m: 192.92390858755007
- case: v0.05-d180
  speed_m_s: 0.05
  direction_deg: 180.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 36120.0
  energy_j: 632931.5549381782
  range_per_energy_m_per_j: 0.018959396014269037
  max_cross_track_m: 656.8795109046171
  worst_miss_m: 306.2109473829372
  fixes: 5.0
  pitch_deg:
  - -22.30653915765337
  - 18.040860478463102
  depth_max_m: 192.92532880009747
- case: v0.05-d225
  speed_m_s: 0.05
  direction_deg: 225.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39150.0
  energy_j: 442779.2075025936
  range_per_energy_m_per_j: 0.027101543606086586
  max_cross_track_m: 288.153910230892
  worst_miss_m: 150.36514878194893
  fixes: 13.0
  pitch_deg:
  - -20.058061275579504
  - 18.02949269198579
  depth_max_m: 172.27737319561612
- case: v0.05-d225
  speed_m_s: 0.05
  direction_deg: 225.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39120.0
  energy_j: 443437.14348463994
  range_per_energy_m_per_j: 0.02706133253904037
  max_cross_track_m: 341.434706631875
  worst_miss_m: 267.6513222583882
  fixes: 13.0
  pitch_deg:
  - -20.176412796026415
  - 18.02965158653138
  depth_max_m: 172.33014458318394
- case: v0.05-d225
  speed_m_s: 0.05
  direction_deg: 225.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 36150.0
  energy_j: 633053.5679951515
  range_per_energy_m_per_j: 0.018955741830827034
  max_cross_track_m: 319.2659469506822
  worst_miss_m: 175.04653530058008
  fixes: 5.0
  pitch_deg:
  - -22.306539172339154
  - 18.118728829830047
  depth_max_m: 192.89223946428453
- case: v0.05-d225
  speed_m_s: 0.05
  direction_deg: 225.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 45900.0
  energy_j: 810198.8340430267
  range_per_energy_m_per_j: 0.014811179053563935
  max_cross_track_m: 487.4715762446908
  worst_miss_m: 404.39455472008274
  fixes: 7.0
  pitch_deg:
  - -22.306539172339154
  - 18.040990855749747
  depth_max_m: 193.04674947061986
- case: v0.05-d270
  speed_m_s: 0.05
  direction_deg: 270.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39120.0
  energy_j: 442859.9009019968
  range_per_energy_m_per_j: 0.02709660544013795
  max_cross_track_m: 254.5945359506317
  worst_miss_m: 150.73658592484256
  fixes: 13.0
  pitch_deg:
  - -20.308200244271497
  - 18.029324594657574
  depth_max_m: 172.25744164174736
- case: v0.05-d270
  speed_m_s: 0.05
  direction_deg: 270.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39060.0
  energy_j: 443176.2376681997
  range_per_energy_m_per_j: 0.027077264031886664
  max_cross_track_m: 376.51393990866643
  worst_miss_m: 275.5399044980874
  fixes: 13.0
  pitch_deg:
  - -20.66451015540585
  - 18.029793449189285
  depth_max_m: 172.3089004519814
- case: v0.05-d270
  speed_m_s: 0.05
  direction_deg: 270.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 36210.0
  energy_j: 633159.7337817128
  range_per_energy_m_per_j: 0.01895256340501448
  max_cross_track_m: 354.75856606267547
  worst_miss_m: 174.2065774498673
  fixes: 5.0
  pitch_deg:
  - -22.306539204697263
  - 18.123246550636892
  depth_max_m: 192.88526836675084
- case: v0.05-d270
  speed_m_s: 0.05
  direction_deg: 270.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39510.0
  energy_j: 694890.8962639031
  range_per_energy_m_per_j: 0.017268897987465767
  max_cross_track_m: 710.6686642458105
  worst_miss_m: 409.12667176573825
  fixes: 6.0
  pitch_deg:
  - -22.306539204697263
  - 18.117747160711858
  depth_max_m: 192.91969665783384
- case: v0.05-d315
  speed_m_s: 0.05
  direction_deg: 315.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39120.0
  energy_j: 442681.95821277745
  range_per_energy_m_per_j: 0.027107497329340303
  max_cross_track_m: 265.02545768422306
  worst_miss_m: 156.48008444072173
  fixes: 13.0
  pitch_deg:
  - -20.222769625364744
  - 18.13468773256609
  depth_max_m: 172.2976654570275
- case: v0.05-d315
  speed_m_s: 0.05
  direction_deg: 315.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 39060.0
  energy_j: 443352.85101189645
  range_per_energy_m_per_j: 0.027066477575618444
  max_cross_track_m: 375.57599129048594
  worst_miss_m: 241.38909058221722
  fixes: 13.0
  pitch_deg:
  - -21.463693287350132
  - 18.131176449130642
  depth_max_m: 172.34443280997314
- case: v0.05-d315
  speed_m_s: 0.05
  direction_deg: 315.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 36240.0
  energy_j: 633174.6150562232
  range_per_energy_m_per_j: 0.01895211796975539
  max_cross_track_m: 251.31888671072238
  worst_miss_m: 170.1533856822335
  fixes: 5.0
  pitch_deg:
  - -22.30653923870932
  - 18.111479174668226
  depth_max_m: 192.95242372259307
- case: v0.05-d315
  speed_m_s: 0.05
  direction_deg: 315.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 37380.0
  energy_j: 659651.5787135962
  range_per_energy_m_per_j: 0.01819142163413224
  max_cross_track_m: 342.60470886694003
  worst_miss_m: 333.7775154500085
  fixes: 5.0
  pitch_deg:
  - -22.30653923870932
  - 18.04082377162204
  depth_max_m: 192.9762928261052
- case: v0.10-d000
  speed_m_s: 0.1
  direction_deg: 0.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 41940.0
  energy_j: 474430.32691956946
  range_per_energy_m_per_j: 0.025293492677660064
  max_cross_track_m: 423.58545440603257
  worst_miss_m: 152.48577562625655
  fixes: 14.0
  pitch_deg:
  - -20.55605181380261
  - 18.11628219639865
  depth_max_m: 172.29050586221
- case: v0.10-d000
  speed_m_s: 0.1
  direction_deg: 0.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 41820.0
  energy_j: 474745.1208681066
  range_per_energy_m_per_j: 0.025276721070997238
  max_cross_track_m: 564.1205113434312
  worst_miss_m: 382.4127366296345
  fixes: 14.0
  pitch_deg:
  - -20.720456292774205
  - 18.080444501729428
  depth_max_m: 172.16804068391843
- case: v0.10-d000
  speed_m_s: 0.1
  direction_deg: 0.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39630.0
  energy_j: 695044.7822280439
  range_per_energy_m_per_j: 0.017265074577687868
  max_cross_track_m: 480.72594120656095
  worst_miss_m: 167.0618575004347
  fixes: 6.0
  pitch_deg:
  - -22.306539298951233
  - 18.092125355658183
  depth_max_m: 192.92594491928364
- case: v0.10-d000
  speed_m_s: 0.1
  direction_deg: 0.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39600.0
  energy_j: 695678.6281530887
  range_per_energy_m_per_j: 0.01724934404246111
  max_cross_track_m: 714.5197094292121
  worst_miss_m: 554.7897266791301
  fixes: 6.0
  pitch_deg:
  - -22.306539298951233
  - 18.152676138991982
  depth_max_m: 192.89289829553158
- case: v0.10-d045
  speed_m_s: 0.1
  direction_deg: 45.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 41880.0
  energy_j: 474476.6646781814
  range_per_energy_m_per_j: 0.0252910224955723
  max_cross_track_m: 513.575176414432
  worst_miss_m: 148.6782488036701
  fixes: 14.0
  pitch_deg:
  - -20.30813339481126
  - 18.252124629368723
  depth_max_m: 172.24789661551844
- case: v0.10-d045
  speed_m_s: 0.1
  direction_deg: 45.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 41760.0
  energy_j: 475571.40964185575
  range_per_energy_m_per_j: 0.025232803647799146
  max_cross_track_m: 660.745793176638
  worst_miss_m: 321.37831308432084
  fixes: 14.0
  pitch_deg:
  - -21.364615646410837
  - 18.134032255914356
  depth_max_m: 172.2526860317761
- case: v0.10-d045
  speed_m_s: 0.1
  direction_deg: 45.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39570.0
  energy_j: 694298.5866825156
  range_per_energy_m_per_j: 0.017283630170325096
  max_cross_track_m: 501.3971661391458
  worst_miss_m: 169.52858477515176
  fixes: 6.0
  pitch_deg:
  - -22.306539271770212
  - 18.121013742932554
  depth_max_m: 192.93596202357097
- case: v0.10-d045
  speed_m_s: 0.1
  direction_deg: 45.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 42480.0
  energy_j: 748668.6937830005
  range_per_energy_m_per_j: 0.016028451703201798
  max_cross_track_m: 672.3413554075605
  worst_miss_m: 579.4511703167182
  fixes: 6.0
  pitch_deg:
  - -22.306539271770212
  - 18.17222855296179
  depth_max_m: 193.04088839528762
- case: v0.10-d090
  speed_m_s: 0.1
  direction_deg: 90.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 41910.0
  energy_j: 474364.97061809985
  range_per_energy_m_per_j: 0.025296977524212932
  max_cross_track_m: 343.1713543834594
  worst_miss_m: 149.93581619249477
  fixes: 14.0
  pitch_deg:
  - -21.41059557377726
  - 18.124435201622724
  depth_max_m: 172.27486325563476
- case: v0.10-d090
  speed_m_s: 0.1
  direction_deg: 90.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 41730.0
  energy_j: 474716.4188631052
  range_per_energy_m_per_j: 0.025278249336179927
  max_cross_track_m: 645.423238924398
  worst_miss_m: 379.4568876555195
  fixes: 14.0
  pitch_deg:
  - -20.30820024744696
  - 18.111151236790892
  depth_max_m: 172.24004024149957
- case: v0.10-d090
  speed_m_s: 0.1
  direction_deg: 90.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 41400.0
  energy_j: 722109.675731379
  range_per_energy_m_per_j: 0.01661797425418232
  max_cross_track_m: 709.7428039541265
  worst_miss_m: 173.67217416544423
  fixes: 6.0
  pitch_deg:
  - -22.306539204697263
  - 18.04407711577522
  depth_max_m: 193.05514875752667
- case: v0.10-d090
  speed_m_s: 0.1
  direction_deg: 90.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39540.0
  energy_j: 695083.1015497264
  range_per_energy_m_per_j: 0.0172641227692708
  max_cross_track_m: 845.8077734959356
  worst_miss_m: 772.3217546236724
  fixes: 6.0
  pitch_deg:
  - -22.306539204697263
  - 18.1201152395741
  depth_max_m: 193.05186667899994
- case: v0.10-d135
  speed_m_s: 0.1
  direction_deg: 135.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 41880.0
  energy_j: 474498.99717409967
  range_per_energy_m_per_j: 0.0252898321629056
  max_cross_track_m: 478.4674412600689
  worst_miss_m: 152.01123459934783
  fixes: 14.0
  pitch_deg:
  - -20.307057244853077
  - 18.029223457670465
  depth_max_m: 172.23711553519425
- case: v0.10-d135
  speed_m_s: 0.1
  direction_deg: 135.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 38940.0
  energy_j: 443787.95560119895
  range_per_energy_m_per_j: 0.02703994069362161
  max_cross_track_m: 638.2123077711785
  worst_miss_m: 392.4020411716687
  fixes: 13.0
  pitch_deg:
  - -20.397886931137105
  - 18.12487553086926
  depth_max_m: 172.19884772757618
- case: v0.10-d135
  speed_m_s: 0.1
  direction_deg: 135.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39510.0
  energy_j: 695769.61604342
  range_per_energy_m_per_j: 0.017247088293736487
  max_cross_track_m: 501.39534219175863
  worst_miss_m: 175.0589252366441
  fixes: 6.0
  pitch_deg:
  - -22.306539138028565
  - 18.11442207284997
  depth_max_m: 192.93075879161057
- case: v0.10-d135
  speed_m_s: 0.1
  direction_deg: 135.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39450.0
  energy_j: 695629.6828719986
  range_per_energy_m_per_j: 0.017250557725565163
  max_cross_track_m: 814.7529877662031
  worst_miss_m: 711.224770957586
  fixes: 6.0
  pitch_deg:
  - -22.306539138028565
  - 18.09051437452197
  depth_max_m: 192.9686196969782
- case: v0.10-d180
  speed_m_s: 0.1
  direction_deg: 180.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 41910.0
  energy_j: 474330.19643182546
  range_per_energy_m_per_j: 0.02529883210107779
  max_cross_track_m: 389.82881619781847
  worst_miss_m: 151.56344767844791
  fixes: 14.0
  pitch_deg:
  - -20.389081273664615
  - 18.10044653033
  depth_max_m: 172.32980325521103
- case: v0.10-d180
  speed_m_s: 0.1
  direction_deg: 180.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 38970.0
  energy_j: 443211.9230842662
  range_per_energy_m_per_j: 0.02707508389326089
  max_cross_track_m: 474.5763181423924
  worst_miss_m: 406.61099104510095
  fixes: 13.0
  pitch_deg:
  - -20.988193292338863
  - 18.076743065042116
  depth_max_m: 172.30706475718594
- case: v0.10-d180
  speed_m_s: 0.1
  direction_deg: 180.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39600.0
  energy_j: 694621.5621705789
  range_per_energy_m_per_j: 0.017275593867978934
  max_cross_track_m: 387.5559261247206
  worst_miss_m: 157.2596079432877
  fixes: 6.0
  pitch_deg:
  - -22.306539110125605
  - 18.040648049251647
  depth_max_m: 192.8970758078041
- case: v0.10-d180
  speed_m_s: 0.1
  direction_deg: 180.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 42600.0
  energy_j: 749294.3226914165
  range_per_energy_m_per_j: 0.016015068627367655
  max_cross_track_m: 718.0261351740625
  worst_miss_m: 647.4858204358915
  fixes: 6.0
  pitch_deg:
  - -22.306539110125605
  - 18.040755244555218
  depth_max_m: 193.05394821629343
- case: v0.10-d225
  speed_m_s: 0.1
  direction_deg: 225.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39120.0
  energy_j: 442919.2037621264
  range_per_energy_m_per_j: 0.02709297745067903
  max_cross_track_m: 383.93512630970434
  worst_miss_m: 154.1107938910361
  fixes: 13.0
  pitch_deg:
  - -20.308195946741552
  - 18.029477206589185
  depth_max_m: 172.25550275542366
- case: v0.10-d225
  speed_m_s: 0.1
  direction_deg: 225.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 38970.0
  energy_j: 443754.72044117376
  range_per_energy_m_per_j: 0.02704196585913451
  max_cross_track_m: 651.7131912332878
  worst_miss_m: 398.1682756171787
  fixes: 13.0
  pitch_deg:
  - -20.81507953932584
  - 18.06417196469064
  depth_max_m: 172.23004274811552
- case: v0.10-d225
  speed_m_s: 0.1
  direction_deg: 225.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39630.0
  energy_j: 695370.8011060271
  range_per_energy_m_per_j: 0.017256979989544157
  max_cross_track_m: 501.39533624649397
  worst_miss_m: 157.18533617167955
  fixes: 6.0
  pitch_deg:
  - -22.306539138391454
  - 18.040461766999293
  depth_max_m: 193.02504976489652
- case: v0.10-d225
  speed_m_s: 0.1
  direction_deg: 225.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39450.0
  energy_j: 695392.2746843154
  range_per_energy_m_per_j: 0.017256447097356086
  max_cross_track_m: 711.1437923519009
  worst_miss_m: 520.6737783836725
  fixes: 6.0
  pitch_deg:
  - -22.306539138391454
  - 18.147781956847645
  depth_max_m: 193.0070036073816
- case: v0.10-d270
  speed_m_s: 0.1
  direction_deg: 270.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 41910.0
  energy_j: 474558.1495010648
  range_per_energy_m_per_j: 0.025286679857076347
  max_cross_track_m: 345.4582858241288
  worst_miss_m: 155.9546976086012
  fixes: 14.0
  pitch_deg:
  - -20.308200244858448
  - 18.02980547509977
  depth_max_m: 172.32435080360145
- case: v0.10-d270
  speed_m_s: 0.1
  direction_deg: 270.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 41790.0
  energy_j: 474771.42723284225
  range_per_energy_m_per_j: 0.025275320526217844
  max_cross_track_m: 575.5467964091383
  worst_miss_m: 388.1820403524156
  fixes: 14.0
  pitch_deg:
  - -20.550810052890647
  - 18.05912685952075
  depth_max_m: 172.25500432764323
- case: v0.10-d270
  speed_m_s: 0.1
  direction_deg: 270.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39600.0
  energy_j: 695456.0108406397
  range_per_energy_m_per_j: 0.017254865603210295
  max_cross_track_m: 709.7428039546384
  worst_miss_m: 157.01648304717006
  fixes: 6.0
  pitch_deg:
  - -22.306539204697263
  - 18.0401542744602
  depth_max_m: 192.95027926166225
- case: v0.10-d270
  speed_m_s: 0.1
  direction_deg: 270.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39570.0
  energy_j: 695232.1452247285
  range_per_energy_m_per_j: 0.01726042169140653
  max_cross_track_m: 788.668218268836
  worst_miss_m: 792.3619087464833
  fixes: 6.0
  pitch_deg:
  - -22.306539204697263
  - 18.186748936235023
  depth_max_m: 193.05174516868325
- case: v0.10-d315
  speed_m_s: 0.1
  direction_deg: 315.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 39090.0
  energy_j: 442835.13539663487
  range_per_energy_m_per_j: 0.02709812081476313
  max_cross_track_m: 236.68825645574722
  worst_miss_m: 158.82521631637226
  fixes: 13.0
  pitch_deg:
  - -20.307039133677765
  - 18.127334117229882
  depth_max_m: 172.32533257601747
- case: v0.10-d315
  speed_m_s: 0.1
  direction_deg: 315.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 41730.0
  energy_j: 475475.6132169653
  range_per_energy_m_per_j: 0.025237887425625456
  max_cross_track_m: 404.9205632482676
  worst_miss_m: 393.5981744475765
  fixes: 14.0
  pitch_deg:
  - -20.735659895261264
  - 18.108202723772017
  depth_max_m: 171.67723875013445
- case: v0.10-d315
  speed_m_s: 0.1
  direction_deg: 315.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 39570.0
  energy_j: 695382.9087427086
  range_per_energy_m_per_j: 0.01725667952020373
  max_cross_track_m: 501.3971657284992
  worst_miss_m: 156.60466385936817
  fixes: 6.0
  pitch_deg:
  - -22.306539271809044
  - 18.040112498608806
  depth_max_m: 193.08465893206133
- case: v0.10-d315
  speed_m_s: 0.1
  direction_deg: 315.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 39480.0
  energy_j: 695492.1439600821
  range_per_energy_m_per_j: 0.01725396915581658
  max_cross_track_m: 543.0624186747646
  worst_miss_m: 675.0422786884081
  fixes: 6.0
  pitch_deg:
  - -22.306539271809044
  - 18.064931559145137
  depth_max_m: 193.01724950963273
- case: v0.20-d000
  speed_m_s: 0.2
  direction_deg: 0.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 53280.0
  energy_j: 601004.4816003041
  range_per_energy_m_per_j: 0.0199665732409306
  max_cross_track_m: 689.4023762148877
  worst_miss_m: 150.25145421399085
  fixes: 18.0
  pitch_deg:
  - -19.851775433788255
  - 18.104091327918344
  depth_max_m: 172.21738219975913
- case: v0.20-d000
  speed_m_s: 0.2
  direction_deg: 0.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 53130.0
  energy_j: 601253.9747597787
  range_per_energy_m_per_j: 0.019958288017629167
  max_cross_track_m: 821.86123641005
  worst_miss_m: 617.4056365192656
  fixes: 18.0
  pitch_deg:
  - -20.80211625373021
  - 18.106799102832912
  depth_max_m: 172.3285529258963
- case: v0.20-d000
  speed_m_s: 0.2
  direction_deg: 0.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 59370.0
  energy_j: 1042302.4882579995
  range_per_energy_m_per_j: 0.011512972611295982
  max_cross_track_m: 664.0921348845953
  worst_miss_m: 164.59186186331877
  fixes: 9.0
  pitch_deg:
  - -22.30653939038481
  - 18.198332675425434
  depth_max_m: 192.9630815541412
- case: v0.20-d000
  speed_m_s: 0.2
  direction_deg: 0.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 56970.0
  energy_j: 1007428.5639507358
  range_per_energy_m_per_j: 0.011911514552397395
  max_cross_track_m: 1463.4512278350355
  worst_miss_m: 1192.3393180944051
  fixes: 8.0
  pitch_deg:
  - -22.30653939038481
  - 18.127288459279296
  depth_max_m: 193.04302183669049
- case: v0.20-d045
  speed_m_s: 0.2
  direction_deg: 45.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 55950.0
  energy_j: 632953.3245070267
  range_per_energy_m_per_j: 0.01895874393162585
  max_cross_track_m: 934.1663230336258
  worst_miss_m: 155.60230998879234
  fixes: 19.0
  pitch_deg:
  - -20.594866864194756
  - 18.052517595197113
  depth_max_m: 172.32652238041425
- case: v0.20-d045
  speed_m_s: 0.2
  direction_deg: 45.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 58350.0
  energy_j: 665891.0750640301
  range_per_energy_m_per_j: 0.018020965364111713
  max_cross_track_m: 1272.9391389865305
  worst_miss_m: 601.170023410062
  fixes: 20.0
  pitch_deg:
  - -20.50292974577305
  - 18.552755397347227
  depth_max_m: 172.26901523996898
- case: v0.20-d045
  speed_m_s: 0.2
  direction_deg: 45.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 57120.0
  energy_j: 1006032.2940526078
  range_per_energy_m_per_j: 0.01192804651594265
  max_cross_track_m: 1006.0788216453568
  worst_miss_m: 154.71814513016807
  fixes: 8.0
  pitch_deg:
  - -22.306539337236355
  - 18.140842902508858
  depth_max_m: 192.92170960572705
- case: v0.20-d045
  speed_m_s: 0.2
  direction_deg: 45.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 56820.0
  energy_j: 1007694.2347732383
  range_per_energy_m_per_j: 0.011908374173342734
  max_cross_track_m: 1046.6272953990274
  worst_miss_m: 1073.9970312572802
  fixes: 8.0
  pitch_deg:
  - -22.306539337236355
  - 18.14844594074403
  depth_max_m: 193.04622532575274
- case: v0.20-d090
  speed_m_s: 0.2
  direction_deg: 90.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 55950.0
  energy_j: 632688.7546316506
  range_per_energy_m_per_j: 0.01896667186219607
  max_cross_track_m: 687.5780099782063
  worst_miss_m: 161.85706899551153
  fixes: 19.0
  pitch_deg:
  - -20.308200250213105
  - 18.135736409033562
  depth_max_m: 172.3036803979741
- case: v0.20-d090
  speed_m_s: 0.2
  direction_deg: 90.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 50190.0
  energy_j: 569731.6222587448
  range_per_energy_m_per_j: 0.021062548630221854
  max_cross_track_m: 808.9218707661139
  worst_miss_m: 707.5443284867354
  fixes: 17.0
  pitch_deg:
  - -21.067347330988586
  - 18.048226803249168
  depth_max_m: 172.28988812219123
- case: v0.20-d090
  speed_m_s: 0.2
  direction_deg: 90.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 57060.0
  energy_j: 1007917.441709745
  range_per_energy_m_per_j: 0.0119057370211237
  max_cross_track_m: 1428.859616790371
  worst_miss_m: 156.94513722067148
  fixes: 8.0
  pitch_deg:
  - -22.306539204697263
  - 18.155736267281235
  depth_max_m: 193.0448580305904
- case: v0.20-d090
  speed_m_s: 0.2
  direction_deg: 90.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 52620.0
  energy_j: 926860.3688208042
  range_per_energy_m_per_j: 0.012946933975898625
  max_cross_track_m: 1501.5334321222208
  worst_miss_m: 1114.8967056093443
  fixes: 8.0
  pitch_deg:
  - -22.306539204697263
  - 18.119200451100703
  depth_max_m: 192.9943414447082
- case: v0.20-d135
  speed_m_s: 0.2
  direction_deg: 135.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 55950.0
  energy_j: 632948.3073911974
  range_per_energy_m_per_j: 0.018958894209639348
  max_cross_track_m: 778.6306205528172
  worst_miss_m: 163.38804241922227
  fixes: 19.0
  pitch_deg:
  - -20.3081808987237
  - 18.08420984944823
  depth_max_m: 172.27297085845746
- case: v0.20-d135
  speed_m_s: 0.2
  direction_deg: 135.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 55500.0
  energy_j: 634749.8170455514
  range_per_energy_m_per_j: 0.018905086189475572
  max_cross_track_m: 1396.197172612381
  worst_miss_m: 612.2583889591755
  fixes: 19.0
  pitch_deg:
  - -20.78787009728975
  - 18.10140790249536
  depth_max_m: 172.18741453816043
- case: v0.20-d135
  speed_m_s: 0.2
  direction_deg: 135.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 52680.0
  energy_j: 926857.3059186736
  range_per_energy_m_per_j: 0.012946976760469029
  max_cross_track_m: 1006.0758473799019
  worst_miss_m: 150.91910588630583
  fixes: 8.0
  pitch_deg:
  - -22.306539070838742
  - 18.12203331907475
  depth_max_m: 192.92640894515532
- case: v0.20-d135
  speed_m_s: 0.2
  direction_deg: 135.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 50340.0
  energy_j: 892006.5641417099
  range_per_energy_m_per_j: 0.013452815800236198
  max_cross_track_m: 1346.8813850691138
  worst_miss_m: 1229.9552150996744
  fixes: 7.0
  pitch_deg:
  - -22.306539070838742
  - 18.124565224167924
  depth_max_m: 192.75864697083404
- case: v0.20-d180
  speed_m_s: 0.2
  direction_deg: 180.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 53130.0
  energy_j: 601127.3597013194
  range_per_energy_m_per_j: 0.019962491818642906
  max_cross_track_m: 544.9217327728368
  worst_miss_m: 143.8953193967728
  fixes: 18.0
  pitch_deg:
  - -21.651496944449512
  - 18.082010380200234
  depth_max_m: 172.27931620229432
- case: v0.20-d180
  speed_m_s: 0.2
  direction_deg: 180.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 47370.0
  energy_j: 538063.8810405586
  range_per_energy_m_per_j: 0.022302184597102617
  max_cross_track_m: 808.5047558165206
  worst_miss_m: 648.799119927227
  fixes: 16.0
  pitch_deg:
  - -21.185263510272865
  - 18.118315779314685
  depth_max_m: 172.2850776542756
- case: v0.20-d180
  speed_m_s: 0.2
  direction_deg: 180.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 49320.0
  energy_j: 864730.5752047497
  range_per_energy_m_per_j: 0.013877154739392274
  max_cross_track_m: 603.3091358474031
  worst_miss_m: 155.45679948058444
  fixes: 7.0
  pitch_deg:
  - -22.30653901469369
  - 18.040917727398487
  depth_max_m: 193.0310806013017
- case: v0.20-d180
  speed_m_s: 0.2
  direction_deg: 180.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 43800.0
  energy_j: 776080.870562115
  range_per_energy_m_per_j: 0.015462306127077203
  max_cross_track_m: 1506.1456305881036
  worst_miss_m: 1282.6661798125217
  fixes: 6.0
  pitch_deg:
  - -22.30653901469369
  - 18.136342366324854
  depth_max_m: 193.00381677141476
- case: v0.20-d225
  speed_m_s: 0.2
  direction_deg: 225.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 55950.0
  energy_j: 633050.6576023991
  range_per_energy_m_per_j: 0.018955828978123982
  max_cross_track_m: 753.1337981285351
  worst_miss_m: 163.14168980912532
  fixes: 19.0
  pitch_deg:
  - -20.791389161237934
  - 18.091036151996022
  depth_max_m: 172.3214142107147
- case: v0.20-d225
  speed_m_s: 0.2
  direction_deg: 225.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 52740.0
  energy_j: 602399.6843986738
  range_per_energy_m_per_j: 0.019920329161491203
  max_cross_track_m: 553.2399416144654
  worst_miss_m: 605.5199010185629
  fixes: 18.0
  pitch_deg:
  - -21.65189765394641
  - 18.107344526197192
  depth_max_m: 172.32251726129806
- case: v0.20-d225
  speed_m_s: 0.2
  direction_deg: 225.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 52740.0
  energy_j: 926031.0320043392
  range_per_energy_m_per_j: 0.012958529018219523
  max_cross_track_m: 1006.0758479977544
  worst_miss_m: 166.76190633341608
  fixes: 8.0
  pitch_deg:
  - -22.30653907048363
  - 18.132845215488576
  depth_max_m: 193.05607833708132
- case: v0.20-d225
  speed_m_s: 0.2
  direction_deg: 225.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 45930.0
  energy_j: 811776.7928028818
  range_per_energy_m_per_j: 0.014782388590546808
  max_cross_track_m: 1266.877521642695
  worst_miss_m: 1226.927383837128
  fixes: 7.0
  pitch_deg:
  - -22.30653907048363
  - 18.107982508727215
  depth_max_m: 193.00024376439063
- case: v0.20-d270
  speed_m_s: 0.2
  direction_deg: 270.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 53190.0
  energy_j: 601339.4340756586
  range_per_energy_m_per_j: 0.019955451646781905
  max_cross_track_m: 687.5780099967315
  worst_miss_m: 160.9378224461074
  fixes: 18.0
  pitch_deg:
  - -20.308200249979205
  - 18.032689769012404
  depth_max_m: 172.32856898564032
- case: v0.20-d270
  speed_m_s: 0.2
  direction_deg: 270.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 53070.0
  energy_j: 601444.1657702045
  range_per_energy_m_per_j: 0.019951976730263728
  max_cross_track_m: 814.183127889833
  worst_miss_m: 650.3416621970104
  fixes: 18.0
  pitch_deg:
  - -20.95967649167639
  - 18.047937197666815
  depth_max_m: 172.31974058745027
- case: v0.20-d270
  speed_m_s: 0.2
  direction_deg: 270.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 54720.0
  energy_j: 953958.8479275162
  range_per_energy_m_per_j: 0.012579158971133925
  max_cross_track_m: 1428.8596167906014
  worst_miss_m: 168.06583161341686
  fixes: 8.0
  pitch_deg:
  - -22.306539204697263
  - 18.04063591732453
  depth_max_m: 192.89383990200483
- case: v0.20-d270
  speed_m_s: 0.2
  direction_deg: 270.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 52590.0
  energy_j: 926683.097119942
  range_per_energy_m_per_j: 0.01294941068558934
  max_cross_track_m: 1449.7902790467324
  worst_miss_m: 1054.050850913211
  fixes: 8.0
  pitch_deg:
  - -22.306539204697263
  - 18.136950240679013
  depth_max_m: 193.015950308507
- case: v0.20-d315
  speed_m_s: 0.2
  direction_deg: 315.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 53220.0
  energy_j: 601371.3910358503
  range_per_energy_m_per_j: 0.01995439121127834
  max_cross_track_m: 479.2979680787023
  worst_miss_m: 161.55537666040945
  fixes: 18.0
  pitch_deg:
  - -21.545385603502712
  - 18.08253552422914
  depth_max_m: 172.31623724264887
- case: v0.20-d315
  speed_m_s: 0.2
  direction_deg: 315.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 52860.0
  energy_j: 602593.2423622106
  range_per_energy_m_per_j: 0.019913930586010393
  max_cross_track_m: 556.1722785696688
  worst_miss_m: 671.1535682966406
  fixes: 18.0
  pitch_deg:
  - -20.8028574879353
  - 18.091495114661818
  depth_max_m: 172.27130013534887
- case: v0.20-d315
  speed_m_s: 0.2
  direction_deg: 315.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 55950.0
  energy_j: 980048.7116618769
  range_per_energy_m_per_j: 0.012244289347262646
  max_cross_track_m: 1006.0802410071618
  worst_miss_m: 165.1450677094769
  fixes: 8.0
  pitch_deg:
  - -22.306539336847123
  - 18.13349633596961
  depth_max_m: 192.8196436521152
- case: v0.20-d315
  speed_m_s: 0.2
  direction_deg: 315.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 52590.0
  energy_j: 927056.3611269302
  range_per_energy_m_per_j: 0.012944196818209406
  max_cross_track_m: 1023.9338933516653
  worst_miss_m: 1373.4385319282992
  fixes: 8.0
  pitch_deg:
  - -22.306539336847123
  - 18.115991724332066
  depth_max_m: 192.76698285439616
- case: v0.30-d000
  speed_m_s: 0.3
  direction_deg: 0.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 149190.0
  energy_j: 1676190.9702376095
  range_per_energy_m_per_j: 0.007159088798992237
  max_cross_track_m: 856.6719724321079
  worst_miss_m: 161.49552732671984
  fixes: 52.0
  pitch_deg:
  - -21.348366612271768
  - 18.11074237789401
  depth_max_m: 172.27164838375109
- case: v0.30-d000
  speed_m_s: 0.3
  direction_deg: 0.0
  mode: 1
  correction: false
  completed: false
  outcome: "no progress toward waypoint 1 of 4: no fix closer than 561 m for 11099 s (failed at t = 16698 s)"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d000
  speed_m_s: 0.3
  direction_deg: 0.0
  mode: 2
  correction: true
  completed: false
  outcome: "no progress toward waypoint 1 of 4: no fix closer than 1260 m for 13087 s (failed at t = 19614 s)"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d000
  speed_m_s: 0.3
  direction_deg: 0.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 118470.0
  energy_j: 2083606.4220885793
  range_per_energy_m_per_j: 0.00575924506316858
  max_cross_track_m: 2341.440471552569
  worst_miss_m: 2045.3888535384983
  fixes: 18.0
  pitch_deg:
  - -22.30653948063336
  - 18.142600286106944
  depth_max_m: 192.8693152762965
- case: v0.30-d045
  speed_m_s: 0.3
  direction_deg: 45.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 149100.0
  energy_j: 1676958.476885495
  range_per_energy_m_per_j: 0.0071558122430597166
  max_cross_track_m: 731.6607452668208
  worst_miss_m: 167.63581559127408
  fixes: 52.0
  pitch_deg:
  - -20.894743004133
  - 18.109646599246936
  depth_max_m: 172.31540422047337
- case: v0.30-d045
  speed_m_s: 0.3
  direction_deg: 45.0
  mode: 1
  correction: false
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d045
  speed_m_s: 0.3
  direction_deg: 45.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 144960.0
  energy_j: 2546849.6772803986
  range_per_energy_m_per_j: 0.004711703288595327
  max_cross_track_m: 1516.9399643703548
  worst_miss_m: 158.41040027132047
  fixes: 22.0
  pitch_deg:
  - -22.30653940177411
  - 18.039848724677224
  depth_max_m: 192.9248406212202
- case: v0.30-d045
  speed_m_s: 0.3
  direction_deg: 45.0
  mode: 2
  correction: false
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d090
  speed_m_s: 0.3
  direction_deg: 90.0
  mode: 1
  correction: true
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d090
  speed_m_s: 0.3
  direction_deg: 90.0
  mode: 1
  correction: false
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d090
  speed_m_s: 0.3
  direction_deg: 90.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 138390.0
  energy_j: 2430090.5705630085
  range_per_energy_m_per_j: 0.004938087553345723
  max_cross_track_m: 2166.6349549563615
  worst_miss_m: 158.28681966291742
  fixes: 21.0
  pitch_deg:
  - -22.306539204697263
  - 18.040986226481497
  depth_max_m: 193.0161663623657
- case: v0.30-d090
  speed_m_s: 0.3
  direction_deg: 90.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 98760.0
  energy_j: 1736205.5104948187
  range_per_energy_m_per_j: 0.006911624187035324
  max_cross_track_m: 2319.4958720248187
  worst_miss_m: 2027.0936052179156
  fixes: 15.0
  pitch_deg:
  - -22.306539204697263
  - 18.081504524191512
  depth_max_m: 192.91577299053938
- case: v0.30-d135
  speed_m_s: 0.3
  direction_deg: 135.0
  mode: 1
  correction: true
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d135
  speed_m_s: 0.3
  direction_deg: 135.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 142140.0
  energy_j: 1618601.91672693
  range_per_energy_m_per_j: 0.007413805628171938
  max_cross_track_m: 883.4352360919279
  worst_miss_m: 937.2818655017654
  fixes: 50.0
  pitch_deg:
  - -20.835605541463174
  - 18.056475245608237
  depth_max_m: 172.2777469170341
- case: v0.30-d135
  speed_m_s: 0.3
  direction_deg: 135.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 118560.0
  energy_j: 2084505.1542008298
  range_per_energy_m_per_j: 0.005756761970972738
  max_cross_track_m: 1516.9428533892592
  worst_miss_m: 172.70537683295717
  fixes: 18.0
  pitch_deg:
  - -22.306539002145865
  - 18.04092436551229
  depth_max_m: 193.02758848399873
- case: v0.30-d135
  speed_m_s: 0.3
  direction_deg: 135.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 111420.0
  energy_j: 1969765.3611246974
  range_per_energy_m_per_j: 0.006092096163752335
  max_cross_track_m: 2085.7646893787523
  worst_miss_m: 2037.1762813915825
  fixes: 17.0
  pitch_deg:
  - -22.306539002145865
  - 18.109721089164392
  depth_max_m: 192.78062139572702
- case: v0.30-d180
  speed_m_s: 0.3
  direction_deg: 180.0
  mode: 1
  correction: true
  completed: true
  outcome: completed
  time_s: 143340.0
  energy_j: 1613131.7753621219
  range_per_energy_m_per_j: 0.007438945895976908
  max_cross_track_m: 627.1755307787507
  worst_miss_m: 155.60118745398466
  fixes: 50.0
  pitch_deg:
  - -20.84229163178635
  - 18.02939753363199
  depth_max_m: 172.1860390970518
- case: v0.30-d180
  speed_m_s: 0.3
  direction_deg: 180.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 128970.0
  energy_j: 1456537.4605946182
  range_per_energy_m_per_j: 0.008238717042746781
  max_cross_track_m: 1492.5406953269608
  worst_miss_m: 956.7263912028142
  fixes: 45.0
  pitch_deg:
  - -21.651772768700244
  - 18.041401698949777
  depth_max_m: 172.24852072570764
- case: v0.30-d180
  speed_m_s: 0.3
  direction_deg: 180.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 105420.0
  energy_j: 1852370.3372878397
  range_per_energy_m_per_j: 0.006478186223587384
  max_cross_track_m: 777.7312331721308
  worst_miss_m: 159.84685376564255
  fixes: 16.0
  pitch_deg:
  - -22.30653891665327
  - 18.1149316794452
  depth_max_m: 193.04116668971173
- case: v0.30-d180
  speed_m_s: 0.3
  direction_deg: 180.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 65730.0
  energy_j: 1158143.7637234689
  range_per_energy_m_per_j: 0.010361407949406574
  max_cross_track_m: 2344.841209661586
  worst_miss_m: 2043.530297453975
  fixes: 10.0
  pitch_deg:
  - -22.30653891665327
  - 18.132506502866235
  depth_max_m: 192.92555779875852
- case: v0.30-d225
  speed_m_s: 0.3
  direction_deg: 225.0
  mode: 1
  correction: true
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d225
  speed_m_s: 0.3
  direction_deg: 225.0
  mode: 1
  correction: false
  completed: true
  outcome: completed
  time_s: 144960.0
  energy_j: 1650247.1255555241
  range_per_energy_m_per_j: 0.007271638177197509
  max_cross_track_m: 900.9994113339562
  worst_miss_m: 948.1916420102037
  fixes: 51.0
  pitch_deg:
  - -21.634255256404057
  - 18.029819467459497
  depth_max_m: 172.31989755330227
- case: v0.30-d225
  speed_m_s: 0.3
  direction_deg: 225.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 120510.0
  energy_j: 2110956.40917246
  range_per_energy_m_per_j: 0.005684627095025736
  max_cross_track_m: 1516.9428546047159
  worst_miss_m: 163.3413269267931
  fixes: 18.0
  pitch_deg:
  - -22.306539002536248
  - 18.039883623983062
  depth_max_m: 193.01278054917876
- case: v0.30-d225
  speed_m_s: 0.3
  direction_deg: 225.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 111450.0
  energy_j: 1969782.1282034577
  range_per_energy_m_per_j: 0.006092044306922723
  max_cross_track_m: 2201.217914592374
  worst_miss_m: 2035.5139134101862
  fixes: 17.0
  pitch_deg:
  - -22.306539002536248
  - 18.071858827526217
  depth_max_m: 192.86627482359341
- case: v0.30-d270
  speed_m_s: 0.3
  direction_deg: 270.0
  mode: 1
  correction: true
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d270
  speed_m_s: 0.3
  direction_deg: 270.0
  mode: 1
  correction: false
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d270
  speed_m_s: 0.3
  direction_deg: 270.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 133800.0
  energy_j: 2341780.7980897194
  range_per_energy_m_per_j: 0.0051243054045830684
  max_cross_track_m: 2166.619821070947
  worst_miss_m: 154.12807203727584
  fixes: 20.0
  pitch_deg:
  - -22.306539204697263
  - 18.04076575297912
  depth_max_m: 193.04337644728383
- case: v0.30-d270
  speed_m_s: 0.3
  direction_deg: 270.0
  mode: 2
  correction: false
  completed: true
  outcome: completed
  time_s: 98790.0
  energy_j: 1736104.1934701104
  range_per_energy_m_per_j: 0.006912027541396868
  max_cross_track_m: 2333.1460840066084
  worst_miss_m: 2029.254960631325
  fixes: 15.0
  pitch_deg:
  - -22.306539204697263
  - 18.040674403371497
  depth_max_m: 192.89466713054665
- case: v0.30-d315
  speed_m_s: 0.3
  direction_deg: 315.0
  mode: 1
  correction: true
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d315
  speed_m_s: 0.3
  direction_deg: 315.0
  mode: 1
  correction: false
  completed: false
  outcome: "not completed by the stop time (150000 s): 2 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
- case: v0.30-d315
  speed_m_s: 0.3
  direction_deg: 315.0
  mode: 2
  correction: true
  completed: true
  outcome: completed
  time_s: 145020.0
  energy_j: 2546715.711401403
  range_per_energy_m_per_j: 0.004711951140159518
  max_cross_track_m: 1516.9414722118572
  worst_miss_m: 170.06233573265013
  fixes: 22.0
  pitch_deg:
  - -22.306539401759395
  - 18.103872864804362
  depth_max_m: 192.76658321757213
- case: v0.30-d315
  speed_m_s: 0.3
  direction_deg: 315.0
  mode: 2
  correction: false
  completed: false
  outcome: "not completed by the stop time (150000 s): 3 of 4 waypoints"
  time_s: .nan
  energy_j: .nan
  range_per_energy_m_per_j: .nan
  max_cross_track_m: .nan
  worst_miss_m: .nan
  fixes: .nan
  pitch_deg:
  - .nan
  - .nan
  depth_max_m: .nan
wall:
- study: combined matrix
  cases: 180
- study: wing cases
  cases: 32
- study: sensor power
  cases: 18
- study: currents
  cases: 60
- study: waypoints in a cross current
  cases: 132
