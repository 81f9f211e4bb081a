# Written by vfsim 0.1.0 calibrate from sensitivity.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/sensitivity.yaml -j 2 --write
objective: 0.05154975230754451
evaluations: 1
shared:
  {}
experiments:
  translational:
    {}
  pivot:
    {}
parameters:
  []
residuals:
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_pos_mm
    target: 6.4582
    sim: 5.650070267868416
    sim_std: 0.01422340405694406
    ratio: 0.8748676516472726
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.3621354700138608
    sim_std: 0.001371441639482105
    ratio: 1.1896697438037478
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.368225306335053
    sim_std: 0.04287636905366313
    ratio: 1.0605911286400445
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.5162732135371044
    sim_std: 0.05493756216151255
    ratio: 1.007436126651361
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_pos_mm
    target: 0.1006
    sim: 0.041321264738173394
    sim_std: 0.0007648790056806098
    ratio: 0.4107481584311471
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.3492
    sim: 0.05036023689923349
    sim_std: 0.0011858821734116113
    ratio: 0.14421602777558273
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.1012
    sim: 0.08627224256097862
    sim_std: 0.0007988902196702232
    ratio: 0.85249251542469
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0831
    sim: 0.007930220470288935
    sim_std: 0.0001600889585050036
    ratio: 0.09542984922128682
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_pos_mm
    target: 3.4864
    sim: 3.1994178078443274
    sim_std: 0.03698935086952407
    ratio: 0.9176852363022967
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.044
    sim: 0.02077552591271865
    sim_std: 0.0005343125676247003
    ratio: 0.47217104347087846
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.435
    sim: 0.036762276670155136
    sim_std: 0.00037378908792185303
    ratio: 0.08451098085093135
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0495
    sim: 0.04897479459002943
    sim_std: 0.0013675839639549507
    ratio: 0.9893897896975642
    completed: true
sensitivity:
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 250
    minus: 225
    plus: 275
    cell_minus: 5.653819697432493
    cell_plus: 5.647010940326876
    elasticity: -0.00600486941700396
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.36408396508403557
    cell_plus: 0.3605449351503452
    elasticity: -0.04867635816080858
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 250
    minus: 225
    plus: 275
    cell_minus: 3.478369501336554
    cell_plus: 3.2790092900980237
    elasticity: -0.2941252517519988
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 250
    minus: 225
    plus: 275
    cell_minus: 2.529168737210065
    cell_plus: 2.5059177297861948
    elasticity: -0.04602395841796898
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.04219867773698097
    cell_plus: 0.04062925287211303
    elasticity: -0.18886946080198097
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.05274703974143016
    cell_plus: 0.048412957443116876
    elasticity: -0.42726795897197306
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.08631999075676905
    cell_plus: 0.08623325131937544
    elasticity: -0.005010021086526411
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.007967096691227029
    cell_plus: 0.007901878960280767
    elasticity: -0.04096050250707436
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 250
    minus: 225
    plus: 275
    cell_minus: 3.3054082421716253
    cell_plus: 3.1135926873690103
    elasticity: -0.2979145696090154
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.02152109151187302
    cell_plus: 0.02016806965283923
    elasticity: -0.3235789419008858
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.038091563039859944
    cell_plus: 0.03572022087772092
    elasticity: -0.3203052411975603
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 250
    minus: 225
    plus: 275
    cell_minus: 0.049060706391246246
    cell_plus: 0.048908519994133696
    elasticity: -0.015482195463011446
    how: central
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 5.650070267868415
    cell_plus: 5.567572274961173
    elasticity: -0.014708880224149073
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.3621354700138608
    cell_plus: 0.37554012417447064
    elasticity: 0.03634695244228382
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.3682253063350536
    cell_plus: 7.359142202247671
    elasticity: 0.7815573870179428
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 2.5162732135371044
    cell_plus: 1.7672505283858317
    elasticity: -0.3533539583222513
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.041321264738173394
    cell_plus: 0.08880845911117684
    elasticity: 0.7651046535612781
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.050360236899233496
    cell_plus: 0.0888268975577891
    elasticity: 0.567487591278481
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.08627224256097861
    cell_plus: 0.08629103885214583
    elasticity: 0.00021784809708804372
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.007930220470288933
    cell_plus: 0.00942262318857147
    elasticity: 0.1724326826326465
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.1994178078443274
    cell_plus: 7.281932814148796
    elasticity: 0.8224274652148151
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.020775525912718654
    cell_plus: 0.052590396702109375
    elasticity: 0.9287578757593544
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.03676227667015513
    cell_plus: 0.15390530101017275
    elasticity: 1.4318652558367948
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.04897479459002943
    cell_plus: 0.03533364591415508
    elasticity: -0.3264701176098485
    how: from 0
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 5.647495799792321
    cell_plus: 5.652614545406732
    elasticity: 0.0049690442875806665
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.3602210092613129
    cell_plus: 0.36405230724534937
    elasticity: 0.05802824979015072
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 3.192244434456299
    cell_plus: 3.5446907999488904
    elasticity: 0.5744064646128035
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 2.490379304910658
    cell_plus: 2.5437735017038348
    elasticity: 0.11635255519625086
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.038897241546137225
    cell_plus: 0.04375862733320505
    elasticity: 0.6459217161244989
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.048269481872864874
    cell_plus: 0.05245494202561241
    elasticity: 0.4560899969582812
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.08622625217471765
    cell_plus: 0.08631765653597034
    elasticity: 0.005811112748412513
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.007911436024890608
    cell_plus: 0.007948961391896268
    elasticity: 0.025953962251348793
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 3.0375056474403976
    cell_plus: 3.361381291444559
    elasticity: 0.5556957828708863
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.019773623787106294
    cell_plus: 0.021780172187725936
    elasticity: 0.5301134286371524
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.034957473518963396
    cell_plus: 0.03857355928525691
    elasticity: 0.5398964909332442
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.04890401763380162
    cell_plus: 0.04905155120705582
    elasticity: 0.016521673434592304
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 5.746398281969566
    cell_plus: 5.554578102230049
    elasticity: -0.1691866453711026
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.36144531158625187
    cell_plus: 0.3628146387735922
    elasticity: 0.01884340219110265
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.36749468936643
    cell_plus: 3.3682643221684305
    elasticity: 0.0011387884930297847
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.5161375377227033
    cell_plus: 2.516108129216792
    elasticity: -5.8244801052045456e-05
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.04118631790236573
    cell_plus: 0.041459911912136
    elasticity: 0.03299371086584789
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.05045121845721279
    cell_plus: 0.05026993501928301
    elasticity: -0.017938410032400903
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08783067862458897
    cell_plus: 0.08473234927098588
    elasticity: -0.17896682923771542
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.007875550513785733
    cell_plus: 0.007985490831346606
    elasticity: 0.0690841287916853
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.1994178078443274
    cell_plus: 3.1994178078443274
    elasticity: 0
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.020775525912718654
    cell_plus: 0.020775525912718654
    elasticity: 0
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.03671308085537353
    cell_plus: 0.03677617794102347
    elasticity: 0.008557197976106106
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.048974576929869736
    cell_plus: 0.04897486544605012
    elasticity: 2.935717393587515e-05
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 5.64995671882381
    cell_plus: 5.650201042576025
    elasticity: 0.00021549005037863742
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.3652670523914532
    cell_plus: 0.35900388496866537
    elasticity: -0.08618860035880173
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.3695790733369857
    cell_plus: 3.366766856455069
    elasticity: -0.004160739202533667
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 2.515696107905798
    cell_plus: 2.5166397535804728
    elasticity: 0.0018688970565901128
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.041321264738173394
    cell_plus: 0.041321264738173394
    elasticity: 0
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.050360236899233496
    cell_plus: 0.050360236899233496
    elasticity: 0
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.08627223338646611
    cell_plus: 0.0862722296921717
    elasticity: -2.1339120486307758e-07
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.00799947708535375
    cell_plus: 0.00786099316063127
    elasticity: -0.08702426828818106
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.2002626026118643
    cell_plus: 3.1985380292905177
    elasticity: -0.0026861430348272155
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.02068572437914418
    cell_plus: 0.02086910089735507
    elasticity: 0.043981609762780906
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.03679876195622392
    cell_plus: 0.03672256805453725
    elasticity: -0.010328875761656373
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.04901595296436784
    cell_plus: 0.04893625375825139
    elasticity: -0.008109347416496571
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 5.649409868667035
    cell_plus: 5.6505782704816205
    elasticity: 0.001030529139614345
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.362118508117655
    cell_plus: 0.36214899090115965
    elasticity: 0.0004194707328267216
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.368366296902893
    cell_plus: 3.3680265513495726
    elasticity: -0.0005026577875945583
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 2.516246192594306
    cell_plus: 2.516119341336561
    elasticity: -0.0002512283455604988
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.04133289114953395
    cell_plus: 0.04130952141757093
    elasticity: -0.00281836213726575
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.05037679856863137
    cell_plus: 0.05034614834737817
    elasticity: -0.0030328521796103066
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.08626820455813966
    cell_plus: 0.08627544672195035
    elasticity: 0.0004183265220805216
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.007930876109744786
    cell_plus: 0.007929578789285673
    elasticity: -0.0008152253363234029
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.1995403496559107
    cell_plus: 3.199209489548258
    elasticity: -0.0005153417350621079
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.020783336816362425
    cell_plus: 0.020772049340213667
    elasticity: -0.0027071702812327845
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.03676770173651461
    cell_plus: 0.03675696183189043
    elasticity: -0.001455839242179076
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.04897401297007292
    cell_plus: 0.04897523987556094
    elasticity: 0.00012484065005828897
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 4.091006891522426
    minus: 3.6819062023701834
    plus: 4.500107580674669
    cell_minus: 5.049526449674199
    cell_plus: 6.242207827428885
    elasticity: 1.0566538939011108
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 4.091006891522426
    minus: 3.6819062023701834
    plus: 4.500107580674669
    cell_minus: 0.33277505339174057
    cell_plus: 0.39114949318663766
    elasticity: 0.8054144412077997
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.5
    cell_minus: 3.3682253063350536
    cell_plus: 3.4191471319958286
    elasticity: 0.015005153042717706
    how: from 0
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.5
    cell_minus: 2.5162732135371044
    cell_plus: 3.268942192068092
    elasticity: 0.26168752053249494
    how: from 0
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 4.091006891522426
    minus: 3.6819062023701834
    plus: 4.500107580674669
    cell_minus: 0.042426994094320485
    cell_plus: 0.04021320451530875
    elasticity: -0.2670514520536685
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 4.091006891522426
    minus: 3.6819062023701834
    plus: 4.500107580674669
    cell_minus: 0.04971716558811051
    cell_plus: 0.05100730137598745
    elasticity: 0.12766452578193382
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 4.091006891522426
    minus: 3.6819062023701834
    plus: 4.500107580674669
    cell_minus: 0.07691256670400438
    cell_plus: 0.09570980436140603
    elasticity: 1.089603353831953
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 4.091006891522426
    minus: 3.6819062023701834
    plus: 4.500107580674669
    cell_minus: 0.007609763868666914
    cell_plus: 0.008266357295667826
    elasticity: 0.41242592693020963
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.5
    cell_minus: 3.1994178078443274
    cell_plus: 3.1947513466805098
    elasticity: -0.0014595991690271343
    how: from 0
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.5
    cell_minus: 0.020775525912718654
    cell_plus: 0.019454200187220827
    elasticity: -0.06571266043258352
    how: from 0
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.5
    cell_minus: 0.03676227667015513
    cell_plus: 0.036752913928249496
    elasticity: -0.00025471584525708766
    how: from 0
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.5
    cell_minus: 0.04897479459002943
    cell_plus: 0.05143816934334036
    elasticity: 0.04907472146115611
    how: from 0
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 5.6417437044933605
    cell_plus: 5.656763232059228
    elasticity: 0.013248951533925388
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.36049763917665406
    cell_plus: 0.3634591073882607
    elasticity: 0.040770207136925855
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.369593627806962
    cell_plus: 3.3664687308479135
    elasticity: -0.004623551223451169
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 2.442701704259608
    cell_plus: 2.5798154245995004
    elasticity: 0.2721532050411522
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.04053221603504745
    cell_plus: 0.04198929304645193
    elasticity: 0.17599751013893486
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.049094276956603095
    cell_plus: 0.051392218981697026
    elasticity: 0.22795710225181834
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.0861725302716333
    cell_plus: 0.08635237244956005
    elasticity: 0.010389292158431216
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.007861319258336346
    cell_plus: 0.007986287156836353
    elasticity: 0.07859407951732923
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.1973640781270363
    cell_plus: 3.2009097951645877
    elasticity: 0.005523156290024416
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.020981046862810895
    cell_plus: 0.020597334706546563
    elasticity: -0.09198062310685769
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.03674233681138988
    cell_plus: 0.036780560068552993
    elasticity: 0.005181448201995942
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.04735737498285713
    cell_plus: 0.05038831821975192
    elasticity: 0.309147305028709
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 5.650070267868415
    cell_plus: 5.650070267868415
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.3621354700138608
    cell_plus: 0.3621354700138608
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.3852912256638845
    cell_plus: 3.352867763136045
    elasticity: -0.04795871403790897
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 2.5151999182948823
    cell_plus: 2.5171344894528516
    elasticity: 0.003831433365405769
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.041321264738173394
    cell_plus: 0.041321264738173394
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.050360236899233496
    cell_plus: 0.050360236899233496
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.08627224256097861
    cell_plus: 0.08627224256097861
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.007930220470288933
    cell_plus: 0.007930220470288933
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.215954280997071
    cell_plus: 3.182876661140884
    elasticity: -0.051520909835179346
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.02084434915746596
    cell_plus: 0.020709754644194573
    elasticity: -0.032282041732453796
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.036690086545773604
    cell_plus: 0.03675117502104779
    elasticity: 0.008290205518609468
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.04897737954187794
    cell_plus: 0.0489727284141509
    elasticity: -0.000473259550891236
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 5.650070267868415
    cell_plus: 5.650070267868415
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.3621354700138608
    cell_plus: 0.3621354700138608
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.3682253063350536
    cell_plus: 3.3682253063350536
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 2.5162732135371044
    cell_plus: 2.5162732135371044
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.041321264738173394
    cell_plus: 0.041321264738173394
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.050360236899233496
    cell_plus: 0.050360236899233496
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.08627224256097861
    cell_plus: 0.08627224256097861
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.007930220470288933
    cell_plus: 0.007930220470288933
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.1994178078443274
    cell_plus: 3.1994178078443274
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.020775525912718654
    cell_plus: 0.020775525912718654
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.03676227667015513
    cell_plus: 0.03676227667015513
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.04897479459002943
    cell_plus: 0.04897479459002943
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 5.629317096711891
    cell_plus: 5.658644297728941
    elasticity: 0.025894177314399105
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.36100513786336075
    cell_plus: 0.3626174640918976
    elasticity: 0.022206880428298117
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.3682253063350536
    cell_plus: 3.3682253063350536
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 2.5162732135371044
    cell_plus: 2.5162732135371044
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.04131941607034941
    cell_plus: 0.04136129694449983
    elasticity: 0.005048444679216788
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.0503621706893524
    cell_plus: 0.050359184253178736
    elasticity: -0.00029551376695920964
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.08627423981006795
    cell_plus: 0.08627150682330287
    elasticity: -0.00015786262143622424
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.007930804115795144
    cell_plus: 0.007930355783100177
    elasticity: -0.0002817159964509956
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.1994178078443274
    cell_plus: 3.1994178078443274
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.020775525912718654
    cell_plus: 0.020775525912718654
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.03676227667015513
    cell_plus: 0.03676227667015513
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.04897479459002943
    cell_plus: 0.04897479459002943
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 5.650070267868415
    cell_plus: 5.650070267868415
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.3621354700138608
    cell_plus: 0.3621354700138608
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.3676736696231644
    cell_plus: 3.3682224108111742
    elasticity: 0.0008119293141991409
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 2.509237762481345
    cell_plus: 2.516274806975899
    elasticity: 0.013955848851723015
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.041321264738173394
    cell_plus: 0.041321264738173394
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.050360236899233496
    cell_plus: 0.050360236899233496
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.08627224256097861
    cell_plus: 0.08627224256097861
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.007930220470288933
    cell_plus: 0.007930220470288933
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.1994178078443274
    cell_plus: 3.1994178078443274
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.020775525912718654
    cell_plus: 0.020775525912718654
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.03676227667015513
    cell_plus: 0.03676227667015513
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.04897479459002943
    cell_plus: 0.04897479459002943
    elasticity: 0
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 5.101458539994604
    cell_plus: 6.1843696166879845
    elasticity: 0.9592760508331912
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.33099210364772363
    cell_plus: 0.39253198322144506
    elasticity: 0.8497678267428402
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 3.357948513893048
    cell_plus: 3.378042478409409
    elasticity: 0.029731133113941034
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 2.335195139193587
    cell_plus: 2.6947786596870054
    elasticity: 0.7137096507983623
    how: central
  - key: control.c_V
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0
    cell_minus: 0
    cell_plus: 0
    elasticity: 0
    how: "n/a: 0 here"
  - key: control.c_V
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0
    cell_minus: 0
    cell_plus: 0
    elasticity: 0
    how: "n/a: 0 here"
  - key: control.c_V
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.07775239965703035
    cell_plus: 0.0947938726684835
    elasticity: 0.9875650157981625
    how: central
  - key: control.c_V
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.007195548477549866
    cell_plus: 0.008667242137258861
    elasticity: 0.9273306167806542
    how: central
  - key: control.c_V
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0
    cell_minus: 0
    cell_plus: 0
    elasticity: 0
    how: "n/a: 0 here"
  - key: control.c_V
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0
    cell_minus: 0
    cell_plus: 0
    elasticity: 0
    how: "n/a: 0 here"
  - key: control.c_V
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.0367620407851909
    cell_plus: 0.03676300045736341
    elasticity: 0.00013008693007998836
    how: central
  - key: control.c_V
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.04428322897292523
    cell_plus: 0.053678814804551105
    elasticity: 0.9588464633157168
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 5.651318313085016
    cell_plus: 5.6487674062026985
    elasticity: -0.002249877719022635
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.330512939983171
    cell_plus: 0.3937521350000759
    elasticity: 0.8724532531827336
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 3.3486312303471046
    cell_plus: 3.3829310640512467
    elasticity: 0.050783887585235
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 2.51461981303011
    cell_plus: 2.515436743717956
    elasticity: 0.0016186702547668183
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.041321264738173394
    cell_plus: 0.041321264738173394
    elasticity: 0
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.050360236899233496
    cell_plus: 0.050360236899233496
    elasticity: 0
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.08627235284886409
    cell_plus: 0.0862721603449353
    elasticity: -1.111948014485559e-05
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.007195526598409969
    cell_plus: 0.008667268735519667
    elasticity: 0.9273610620610914
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 3.1829928769200433
    cell_plus: 3.2128118462255997
    elasticity: 0.046467212351445894
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 0.020796524732001685
    cell_plus: 0.02075294895886456
    elasticity: -0.010452634712994567
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 0.036639905979917724
    cell_plus: 0.036827424889777464
    elasticity: 0.02543886852139127
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 0.048915687201859716
    cell_plus: 0.0490322872062583
    elasticity: 0.011864497597341211
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 5.107840362607638
    cell_plus: 6.161559143410674
    elasticity: 0.9346315740214096
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.3322112866891529
    cell_plus: 0.39054902780607664
    elasticity: 0.8062081022829293
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 3.0400309715462677
    cell_plus: 3.6382718331049957
    elasticity: 0.8952034276632143
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.5417250777911207
    cell_plus: 2.495708914572143
    elasticity: -0.09104564073568017
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.04095411634299937
    cell_plus: 0.04050410593850046
    elasticity: -0.055060238102886606
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.04656944486528449
    cell_plus: 0.053519109596538515
    elasticity: 0.6931462615319256
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.08691765059723344
    cell_plus: 0.0854457895745631
    elasticity: -0.08510954082594288
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.008221830000402433
    cell_plus: 0.007596806008806079
    elasticity: -0.3940032944822065
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.8932315098298615
    cell_plus: 3.4513042621096854
    elasticity: 0.8789432819468607
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.01880715912815258
    cell_plus: 0.021286164943351643
    elasticity: 0.6170294381001179
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.03993559934336172
    cell_plus: 0.03388032524723483
    elasticity: -0.8194204446984434
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.05400041691863718
    cell_plus: 0.044696770686836675
    elasticity: -0.9422926050416
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 5.615900101632583
    cell_plus: 5.660508763246522
    elasticity: 0.03942726795337094
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.3571093478613652
    cell_plus: 0.3660867000586035
    elasticity: 0.12372588477067316
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.826023820900154
    cell_plus: 3.8964371379396714
    elasticity: 1.6005917907258675
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.490757353669777
    cell_plus: 2.526808316566719
    elasticity: 0.07161060072648794
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.03736594820377775
    cell_plus: 0.04434107839365544
    elasticity: 0.8528983799008806
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.044217041949816925
    cell_plus: 0.05614197146831284
    elasticity: 1.1898768154352737
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08621013934405804
    cell_plus: 0.08607391837229106
    elasticity: -0.007880341031887
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0077442956003867585
    cell_plus: 0.008003088853745375
    elasticity: 0.16380594595030115
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.6945150852384714
    cell_plus: 3.6889283418645604
    elasticity: 1.5653393535307156
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.01736637814720635
    cell_plus: 0.023356368412013735
    elasticity: 1.4767160537768436
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.03345324449944037
    cell_plus: 0.03974211693598203
    elasticity: 0.8584348979855488
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0486352335423672
    cell_plus: 0.04920158093007265
    elasticity: 0.05769411139089859
    how: central
