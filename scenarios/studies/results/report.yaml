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
wall:
- study: combined matrix
  cases: 180
- study: wing cases
  cases: 32
- study: sensor power
  cases: 18
- study: currents
  cases: 60
