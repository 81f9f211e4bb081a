# Written by vfsim 0.2.0 calibrate from sensitivity.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/sensitivity.yaml -j 2 --write
objective: 0.9447543184778376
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
    sim: 3.3137558173674204
    sim_std: 0.00482487893499941
    ratio: 0.5131082681501689
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.6170682239390316
    sim_std: 0.0015606733913666455
    ratio: 2.0271623651085138
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.1652571542855723
    sim_std: 0.023734859440519784
    ratio: 0.996680255143766
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.5295276316182846
    sim_std: 0.02235145154684359
    ratio: 1.012742776001235
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_pos_mm
    target: 0.1006
    sim: 0.07798080318747252
    sim_std: 0.0010401483438927399
    ratio: 0.7751570893386931
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.3492
    sim: 0.0015314310454891877
    sim_std: 6.60526463887458e-05
    ratio: 0.004385541367380262
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.1012
    sim: 0.050389821450294345
    sim_std: 0.0003355110398493419
    ratio: 0.49792313686061607
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0831
    sim: 0.024250812636925686
    sim_std: 0.0003483986177185338
    ratio: 0.2918268668703452
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_pos_mm
    target: 3.4864
    sim: 0.7484761939771596
    sim_std: 0.04833209888289382
    ratio: 0.214684543935624
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.044
    sim: 0.01375536746132193
    sim_std: 0.0014666512275526339
    ratio: 0.3126219877573166
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.435
    sim: 0.08225180233545999
    sim_std: 0.0008420928737786319
    ratio: 0.18908460307002298
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0495
    sim: 0.05370946800990438
    sim_std: 0.0004671596896647553
    ratio: 1.085039757775846
    completed: true
sensitivity:
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 3.3350268864260215
    cell_plus: 3.296375294903207
    elasticity: -0.058091550911083326
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.6219374036015783
    cell_plus: 0.6130901712284045
    elasticity: -0.0713977044590632
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 3.5901744628014884
    cell_plus: 2.8480635373553214
    elasticity: -1.1539377730326534
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 2.5921699790142245
    cell_plus: 2.477918148983566
    elasticity: -0.22462972472440917
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.0844907187952952
    cell_plus: 0.07270144143084813
    elasticity: -0.748891011665729
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.00169870171240763
    cell_plus: 0.0013950331934994597
    elasticity: -0.9814390220007939
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.05074742901323625
    cell_plus: 0.050106027967898564
    elasticity: -0.06338562388498241
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.024456032274355517
    cell_plus: 0.02409186653878927
    elasticity: -0.07476233002597477
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.7454183500555082
    cell_plus: 0.8189451969688747
    elasticity: 0.4687857504956399
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.014099398107943558
    cell_plus: 0.013786347169246599
    elasticity: -0.11189148547833917
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.08910550436627813
    cell_plus: 0.07672683265446992
    elasticity: -0.7453486090150357
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.05600006808477743
    cell_plus: 0.05185304993841575
    elasticity: -0.38340999949977866
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 3.334964738925399
    cell_plus: 3.2963976924475453
    elasticity: -0.05796482821856342
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.6219312861918947
    cell_plus: 0.6130942570327013
    elasticity: -0.07131547840525782
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 3.588457153337009
    cell_plus: 2.8488151039587764
    elasticity: -1.1502386656818528
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 2.5919116168402634
    cell_plus: 2.478097403966151
    elasticity: -0.22377253159543314
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.0844690641946174
    cell_plus: 0.07271541475810571
    elasticity: -0.7466559493400489
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.0016953375794761423
    cell_plus: 0.0013972147683543143
    elasticity: -0.9637734031399535
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.05074695652112848
    cell_plus: 0.050106232191733095
    elasticity: -0.06331891494353456
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.02446044358805829
    cell_plus: 0.024088710748326803
    elasticity: -0.07631392433766561
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.8344483354935516
    cell_plus: 0.750947636424152
    elasticity: -0.5254125721290261
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.014090227726654825
    cell_plus: 0.012653429044699613
    elasticity: -0.5359688351791567
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.08899879525042453
    cell_plus: 0.07679598116226877
    elasticity: -0.7348881839506383
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 4.5621336389978335
    minus: 4.10592027509805
    plus: 5.018347002897618
    cell_minus: 0.05591919468710784
    cell_plus: 0.051902537179710904
    elasticity: -0.371454444725268
    how: central
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.3137558173674204
    cell_plus: 3.223177580264877
    elasticity: -0.027714535010801806
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.6170682239390315
    cell_plus: 0.6150992638178207
    elasticity: -0.003195932073658691
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.1652571542855727
    cell_plus: 6.921641505564124
    elasticity: 0.7824186516111186
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 2.529527631618285
    cell_plus: 2.648711664810811
    elasticity: 0.04604077912236489
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.07798080318747252
    cell_plus: 0.11017742607380869
    elasticity: 0.34562934725224065
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.0015314310454891877
    cell_plus: 0.002345801740757202
    elasticity: 0.4264246150683039
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.05038982145029434
    cell_plus: 0.050449879039446276
    elasticity: 0.00119114983406858
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.02425081263692569
    cell_plus: 0.02462425872124731
    elasticity: 0.015281956291515691
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.7484761939771595
    cell_plus: 1.928604019957537
    elasticity: 0.946512316085499
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.01375536746132193
    cell_plus: 0.03989407776905829
    elasticity: 1.0647987772737906
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.08225180233545999
    cell_plus: 0.18644211833138194
    elasticity: 0.8183355311420121
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.05370946800990437
    cell_plus: 0.05780272890036817
    elasticity: 0.07344668836587614
    how: from 0
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 3.3106989445215347
    cell_plus: 3.3168645768107337
    elasticity: 0.010205066096804149
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.6161186772189761
    cell_plus: 0.6180167637843416
    elasticity: 0.016871181927762793
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 3.0095486563661122
    cell_plus: 3.324133885016202
    elasticity: 0.5452950092574027
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 2.5035208040870565
    cell_plus: 2.5555555780918673
    elasticity: 0.11283133502737343
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.07654763273619918
    cell_plus: 0.07943978616836644
    elasticity: 0.20341056447271008
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.001526194343391885
    cell_plus: 0.0015364059973091758
    elasticity: 0.03657626420662728
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.05032973950506844
    cell_plus: 0.05045069898679747
    elasticity: 0.013166060834022955
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.02422796162788131
    cell_plus: 0.024273561411001274
    elasticity: 0.010313343997943583
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.8103832366478888
    cell_plus: 0.800797664355619
    elasticity: -0.06526357217637013
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.012950434691966897
    cell_plus: 0.013888730696178036
    elasticity: 0.38365411488694784
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.08153260131670016
    cell_plus: 0.08305214225359907
    elasticity: 0.10128080507398417
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.053177605642780235
    cell_plus: 0.054239810568768344
    elasticity: 0.10847751823576808
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.3597538843070676
    cell_plus: 3.2681620132772013
    elasticity: -0.1377379545895431
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.6164944748539458
    cell_plus: 0.6176513936498339
    elasticity: 0.009342918281712255
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.1095256862694627
    cell_plus: 3.2241513475886197
    elasticity: 0.1803928839431405
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.52483789846782
    cell_plus: 2.534164945019365
    elasticity: 0.01837493251574345
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.07776724087464774
    cell_plus: 0.07822177333068724
    elasticity: 0.02904144055945937
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0015283183660942635
    cell_plus: 0.0015491612707368328
    elasticity: 0.06750185907898587
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.051098550642607425
    cell_plus: 0.04968746523248676
    elasticity: -0.13954922961615088
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.024134255779206217
    cell_plus: 0.024369664257213333
    elasticity: 0.04837207417065153
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.7421142961315436
    cell_plus: 0.7573550393696756
    elasticity: 0.10130469043841896
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.014116898718646345
    cell_plus: 0.012568894573622494
    elasticity: -0.5787964858849599
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08251385967085545
    cell_plus: 0.0820020938499567
    elasticity: -0.031003498209393344
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.05370954530557063
    cell_plus: 0.05370942932828132
    elasticity: -1.0760637251938218e-05
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.3136513286185925
    cell_plus: 3.3138632762288522
    elasticity: 0.0003187306810787758
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.6217307570224794
    cell_plus: 0.6124051189299197
    elasticity: -0.07531298935985789
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.1726847297642
    cell_plus: 3.157872162331829
    elasticity: -0.023320360341114964
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 2.5350027182941477
    cell_plus: 2.5240437830162894
    elasticity: -0.02158969016905864
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.07797785901086195
    cell_plus: 0.07798372243241915
    elasticity: 0.00037469640749130577
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.0015313198859455365
    cell_plus: 0.0015315411315831385
    elasticity: 0.0007199352966658667
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.05038978942654534
    cell_plus: 0.05038986927479661
    elasticity: 7.896571387599375e-06
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.024431694304616364
    cell_plus: 0.024070037906677597
    elasticity: -0.07431782517272623
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.7342125675191914
    cell_plus: 0.8114987116083524
    elasticity: 0.4987485135443786
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.013458180182807963
    cell_plus: 0.015515816487740574
    elasticity: 0.7089864750005751
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.08225744328142037
    cell_plus: 0.08224505675427128
    elasticity: -0.0007504523069835988
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.053858291882502796
    cell_plus: 0.053553443731913085
    elasticity: -0.02828648844409023
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.3134350735987597
    cell_plus: 3.314053135362263
    elasticity: 0.000929456254226534
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.6170182105482439
    cell_plus: 0.6171075996399171
    elasticity: 0.0007218901727501996
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.1656676009008957
    cell_plus: 3.164905220962592
    elasticity: -0.0012002576772395285
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 2.5295132630414763
    cell_plus: 2.5295421252703174
    elasticity: 5.6859949730106556e-05
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.07799745573850356
    cell_plus: 0.07796684437487988
    elasticity: -0.001956156157460242
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.0015330472002341976
    cell_plus: 0.0015301385332131925
    elasticity: -0.009463828173287501
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.05038832612457187
    cell_plus: 0.05039130732800112
    elasticity: 0.0002948253872594443
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.02425175323404649
    cell_plus: 0.02424972820144129
    elasticity: -0.0004161242796643557
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.7623990071332978
    cell_plus: 0.7710286651617185
    elasticity: 0.056089415528610534
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.014073629576275335
    cell_plus: 0.01305530369990595
    elasticity: -0.37428653105109966
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.0822657757722508
    cell_plus: 0.08223768301622164
    elasticity: -0.0017020227390656193
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.0537096651611405
    cell_plus: 0.053709290502997255
    elasticity: -3.476164263617023e-05
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 2.9693996684580104
    cell_plus: 3.660646256517173
    elasticity: 1.0429021717005282
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.5612676470954062
    cell_plus: 0.6733601371895525
    elasticity: 0.9073692956230741
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 3.425016978959933
    cell_plus: 2.967107482136924
    elasticity: -0.7151959194436427
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 2.4146870192469394
    cell_plus: 2.6369072852995004
    elasticity: 0.43871411987476755
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.07912126490173445
    cell_plus: 0.07681921919126626
    elasticity: -0.14714064510589542
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.001634656486839585
    cell_plus: 0.0014434590817451586
    elasticity: -0.6198728171752925
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.04523569699409032
    cell_plus: 0.055596180965953035
    elasticity: 1.0276935509130025
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.02298020994747435
    cell_plus: 0.025577945321175067
    elasticity: 0.5336955680505334
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.8773701014484544
    cell_plus: 0.7329077277305512
    elasticity: -0.8965389814852455
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.009732089371856347
    cell_plus: 0.021424802169165258
    elasticity: 3.932415845782308
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.08085041122568147
    cell_plus: 0.08399724430498844
    elasticity: 0.19027850596109586
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 5.489440301792908
    minus: 4.940496271613617
    plus: 6.0383843319722
    cell_minus: 0.050621582489594585
    cell_plus: 0.05682279270273514
    elasticity: 0.5758663873554387
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.3072317392884663
    cell_plus: 3.3191769842701935
    elasticity: 0.017966494599615492
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.6153316231331837
    cell_plus: 0.6185022449574648
    elasticity: 0.025611484580584168
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.102494429832675
    cell_plus: 3.2222031090319287
    elasticity: 0.188661718398863
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 2.559395386098402
    cell_plus: 2.5012839148363226
    elasticity: -0.11445062897789259
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.07710981341714623
    cell_plus: 0.07881817243667093
    elasticity: 0.10919895782365022
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.0015014183983065234
    cell_plus: 0.0015676763100353805
    elasticity: 0.2151993613692215
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.0502931610595325
    cell_plus: 0.05046736676213912
    elasticity: 0.01723131438667837
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.024085616556936335
    cell_plus: 0.0243848492879294
    elasticity: 0.06152951046369512
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.7910820743759625
    cell_plus: 0.7853574380136155
    elasticity: -0.03619249658338623
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.01347294357204072
    cell_plus: 0.013186403163505465
    elasticity: -0.10712704786557446
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.08212098841294169
    cell_plus: 0.0823706038287554
    elasticity: 0.015124257811578775
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.053578051513766496
    cell_plus: 0.05382122144119925
    elasticity: 0.02256603751391951
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.3137558173674204
    cell_plus: 3.3137558173674204
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.6170682239390315
    cell_plus: 0.6170682239390315
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.2319906246439274
    cell_plus: 3.0974598136480203
    elasticity: -0.21186889860003758
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 2.539696889341792
    cell_plus: 2.520363316229334
    elasticity: -0.038080671165247236
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.07798080318747252
    cell_plus: 0.07798080318747252
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.0015314310454891877
    cell_plus: 0.0015314310454891877
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.05038982145029434
    cell_plus: 0.05038982145029434
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.02425081263692569
    cell_plus: 0.02425081263692569
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.7926466304706387
    cell_plus: 0.7926482426733572
    elasticity: 1.0135744021126613e-05
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.015152865213399648
    cell_plus: 0.013100969710552697
    elasticity: -0.7250853721399472
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.08293138507389083
    cell_plus: 0.08173750048100951
    elasticity: -0.07226108047850002
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.05404166582439703
    cell_plus: 0.053451239467512214
    elasticity: -0.05474397677332849
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.3137558173674204
    cell_plus: 3.3137558173674204
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.6170682239390315
    cell_plus: 0.6170682239390315
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.1652571542855727
    cell_plus: 3.1652571542855727
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 2.529527631618285
    cell_plus: 2.529527631618285
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.07798080318747252
    cell_plus: 0.07798080318747252
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.0015314310454891877
    cell_plus: 0.0015314310454891877
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.05038982145029434
    cell_plus: 0.05038982145029434
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.02425081263692569
    cell_plus: 0.02425081263692569
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.7484761939771595
    cell_plus: 0.7484761939771595
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.01375536746132193
    cell_plus: 0.01375536746132193
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.08225180233545999
    cell_plus: 0.08225180233545999
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.05370946800990437
    cell_plus: 0.05370946800990437
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.311855394601649
    cell_plus: 3.3152293924151164
    elasticity: 0.005074208952341231
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.6167523982561621
    cell_plus: 0.6173134636817469
    elasticity: 0.004531283537881466
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.2203632818902066
    cell_plus: 3.100275539032971
    elasticity: -0.18938082846440377
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 2.4755678316802032
    cell_plus: 2.5758632305968625
    elasticity: 0.19791089267373826
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.07793552360280002
    cell_plus: 0.07816254601251794
    elasticity: 0.014494977408832628
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.001525535253437209
    cell_plus: 0.00155058911441998
    elasticity: 0.08117576990756938
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.05039017253136733
    cell_plus: 0.050389748353275234
    elasticity: -4.1948869483307096e-05
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.024253400475502427
    cell_plus: 0.024249838997846402
    elasticity: -0.0007318220977138172
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.7484761939771595
    cell_plus: 0.7484761939771595
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.01375536746132193
    cell_plus: 0.01375536746132193
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.08225180233545999
    cell_plus: 0.08225180233545999
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.05370946800990437
    cell_plus: 0.05370946800990437
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.3137558173674204
    cell_plus: 3.3137558173674204
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.6170682239390315
    cell_plus: 0.6170682239390315
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.155130305813556
    cell_plus: 3.173092415390417
    elasticity: 0.028289338474259813
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 2.515280542636108
    cell_plus: 2.541624710978427
    elasticity: 0.05192178863260294
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.07798080318747252
    cell_plus: 0.07798080318747252
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.0015314310454891877
    cell_plus: 0.0015314310454891877
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.05038982145029434
    cell_plus: 0.05038982145029434
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.02425081263692569
    cell_plus: 0.02425081263692569
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.7484761939771595
    cell_plus: 0.7484761939771595
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.01375536746132193
    cell_plus: 0.01375536746132193
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.08225180233545999
    cell_plus: 0.08225180233545999
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.05370946800990437
    cell_plus: 0.05370946800990437
    elasticity: 0
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 3.008709370361686
    cell_plus: 3.618317621162855
    elasticity: 0.919406621144246
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 0.561725668918871
    cell_plus: 0.6723158315025565
    elasticity: 0.8955698286359319
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 3.3271911483860404
    cell_plus: 3.0430966992778643
    elasticity: -0.44477247081222904
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 2.4505630341192064
    cell_plus: 2.5931853425641624
    elasticity: 0.281900523219524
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
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 0.04575625753590603
    cell_plus: 0.055036407930623386
    elasticity: 0.9202458239960618
    how: central
  - key: control.c_V
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 0.022035642708141092
    cell_plus: 0.02647577580052912
    elasticity: 0.9147769598322144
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
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 0.08117632886019663
    cell_plus: 0.08357986785262765
    elasticity: 0.14540731866442563
    how: central
  - key: control.c_V
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.01
    minus: 0.009000000000000001
    plus: 0.011000000000000001
    cell_minus: 0.05084718697043226
    cell_plus: 0.056584331388922694
    elasticity: 0.5327500123440247
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 3.315146383027893
    cell_plus: 3.31235095027168
    elasticity: -0.004203833955469134
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.5615946585163453
    cell_plus: 0.6725302690473421
    elasticity: 0.8983213931970734
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 3.0116115352007626
    cell_plus: 3.295206743319674
    elasticity: 0.4484639926825772
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 2.4151014574766667
    cell_plus: 2.6265135847953665
    elasticity: 0.418177830152288
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.07798126377401904
    cell_plus: 0.07797918930658458
    elasticity: -0.00013256783789463344
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.00168816292565348
    cell_plus: 0.0014021660196182862
    elasticity: -0.925011562590874
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.050390196431603335
    cell_plus: 0.05038944836049697
    elasticity: -7.398030157632486e-05
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.022035607154985665
    cell_plus: 0.026475817838878618
    elasticity: 0.9147929125493757
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.7847131534723221
    cell_plus: 0.8445534539869511
    elasticity: 0.3662208339417584
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.010099792036581755
    cell_plus: 0.02262001940132426
    elasticity: 4.018127775654979
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.08213046876995782
    cell_plus: 0.08234829058770986
    elasticity: 0.013198903395545452
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.050389230346129986
    cell_plus: 0.0569844481952978
    elasticity: 0.6129491055475206
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 2.9987277680661535
    cell_plus: 3.6196746210572903
    elasticity: 0.937835074862486
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.5626420446032423
    cell_plus: 0.6703696662348037
    elasticity: 0.8730007863813196
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.7797491603305975
    cell_plus: 3.4743693052195415
    elasticity: 1.1115338669423374
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.3990694396254963
    cell_plus: 2.640744386215527
    elasticity: 0.478295612579546
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.07939834761317871
    cell_plus: 0.07482108832907243
    elasticity: -0.29589662907094394
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.001628852213309673
    cell_plus: 0.0014189971648333336
    elasticity: -0.6873210992519936
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.05090848330213729
    cell_plus: 0.04989347034218016
    elasticity: -0.10036062489109521
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.024858446317553046
    cell_plus: 0.02349463839583817
    elasticity: -0.2811837820481585
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.7657985564144983
    cell_plus: 0.7454239203327814
    elasticity: -0.13437974479086326
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.01386610674684502
    cell_plus: 0.013486818325962461
    elasticity: -0.13821006973749247
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.08522702087989241
    cell_plus: 0.0796782129026832
    elasticity: -0.33548668021945205
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.05597952675557435
    cell_plus: 0.051559015171915856
    elasticity: -0.4099201070853688
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.2881789613949657
    cell_plus: 3.3314155449688054
    elasticity: 0.06509868247619265
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.6123451638328465
    cell_plus: 0.6206949225856911
    elasticity: 0.06749155123929991
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.5012712673710698
    cell_plus: 3.8771835200595874
    elasticity: 2.1842246700068833
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.450527699489852
    cell_plus: 2.6028624514359695
    elasticity: 0.3005341325221255
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.07453424279405714
    cell_plus: 0.07979187609886322
    elasticity: 0.33967611084787264
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0014601214607394247
    cell_plus: 0.0015849224247339111
    elasticity: 0.4087085959901183
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.05016172698533861
    cell_plus: 0.05054341478635948
    elasticity: 0.03777502445035311
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.023705632184253294
    cell_plus: 0.024503483518204427
    elasticity: 0.16495994579824313
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.6844972195364676
    cell_plus: 0.8819170872937484
    elasticity: 1.262832437910745
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.02072881154673496
    cell_plus: 0.008624152918385657
    elasticity: -4.370134099238124
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.07671526450332258
    cell_plus: 0.08742752981286034
    elasticity: 0.6513632442391002
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0522844766926003
    cell_plus: 0.0535546950772583
    elasticity: 0.11961863816543898
    how: central
