# Written by vfsim 0.2.0 calibrate from sensitivity.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/sensitivity.yaml -j 2 --write
objective: 0.044528306497022614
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
    sim: 5.684629842009599
    sim_std: 0.014311036378359796
    ratio: 0.8802189219921339
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.35951386853409534
    sim_std: 0.001362025818807121
    ratio: 1.1810573867742948
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.102279582924588
    sim_std: 0.04062617184734933
    ratio: 0.9768497962480597
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.50542285793831
    sim_std: 0.055383040157066715
    ratio: 1.0030919878041038
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_pos_mm
    target: 0.1006
    sim: 0.03923507893086891
    sim_std: 0.000743578805469341
    ratio: 0.3900107249589355
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.3492
    sim: 0.044595029674020126
    sim_std: 0.0011602034131708058
    ratio: 0.12770627054415842
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.1012
    sim: 0.08684546398103156
    sim_std: 0.0007912572169532546
    ratio: 0.8581567587058455
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0831
    sim: 0.00787229241120427
    sim_std: 0.00015630569449754164
    ratio: 0.09473276066431131
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_pos_mm
    target: 3.4864
    sim: 2.9408343156887007
    sim_std: 0.035009870977629455
    ratio: 0.8435160382310408
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.044
    sim: 0.018955069064011426
    sim_std: 0.0004406322819195792
    ratio: 0.4307970241820779
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.435
    sim: 0.03376300286164548
    sim_std: 0.00030199262542607904
    ratio: 0.07761609853251834
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0495
    sim: 0.04883337453887232
    sim_std: 0.0013756270656467714
    ratio: 0.9865328189671175
    completed: true
sensitivity:
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 5.687358063115195
    cell_plus: 5.682357470934204
    elasticity: -0.00438346866529795
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.3609275138065114
    cell_plus: 0.3583589316300182
    elasticity: -0.0355909412978523
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 3.1819590016105637
    cell_plus: 3.0372020182790824
    elasticity: -0.23202362645495053
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 2.5146285745837456
    cell_plus: 2.497865291444214
    elasticity: -0.03333134856623281
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.039807735397574144
    cell_plus: 0.03878022058166341
    elasticity: -0.13031754459012523
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.046320483673563506
    cell_plus: 0.04318743305637813
    elasticity: -0.34900324431677143
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.08687945039689482
    cell_plus: 0.08681742453311782
    elasticity: -0.0035589908743261754
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.007894355023380742
    cell_plus: 0.00785532035987665
    elasticity: -0.024701638520895512
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 3.0175598443702207
    cell_plus: 2.8782356674421052
    elasticity: -0.23556511411592823
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.019492113902645478
    cell_plus: 0.018515758495667462
    elasticity: -0.2560801831495383
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.03468298433259278
    cell_plus: 0.033023661750997135
    elasticity: -0.24430510010800352
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.04889143254539403
    cell_plus: 0.04878721847105463
    elasticity: -0.010633418990670525
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 5.687358881502745
    cell_plus: 5.682374324769426
    elasticity: -0.00436940536033983
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.360927911277986
    cell_plus: 0.3583590821745675
    elasticity: -0.03559433569136604
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 3.181949394656518
    cell_plus: 3.037216378994149
    elasticity: -0.23198501862817766
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 2.5146901099174914
    cell_plus: 2.497925389477633
    elasticity: -0.0333333975745124
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.03980802334862783
    cell_plus: 0.03877972418776681
    elasticity: -0.13041737871545847
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.046319875479268996
    cell_plus: 0.04318801226639065
    elasticity: -0.34887097949465723
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.08687946878676774
    cell_plus: 0.08681776533955199
    elasticity: -0.0035404835654232435
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.007894473835829079
    cell_plus: 0.007855219122296505
    elasticity: -0.024840861872403048
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 3.017504789391809
    cell_plus: 2.878222872105717
    elasticity: -0.23549634734802627
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.019493657333576064
    cell_plus: 0.018514638367484477
    elasticity: -0.2567762337603161
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.03467083308972696
    cell_plus: 0.03303437542064664
    elasticity: -0.24094245406550227
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 28.625095209456134
    minus: 25.762585688510523
    plus: 31.48760473040175
    cell_minus: 0.04889065261663913
    cell_plus: 0.04878728397877835
    elasticity: -0.010547232477241531
    how: central
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 5.684629842009599
    cell_plus: 5.602170162299998
    elasticity: -0.014611962085421783
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.35951386853409534
    cell_plus: 0.3730463935608798
    elasticity: 0.03695003772670906
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.102279582924588
    cell_plus: 7.136421082063868
    elasticity: 0.8330742110887848
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 2.50542285793831
    cell_plus: 1.752897042472563
    elasticity: -0.3571876538297412
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.03923507893086891
    cell_plus: 0.0854258075993417
    elasticity: 0.7780770345321124
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.044595029674020126
    cell_plus: 0.10109674936400405
    elasticity: 0.8184555622997218
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.08684546398103156
    cell_plus: 0.08686511932711029
    elasticity: 0.0002262999270199545
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.00787229241120427
    cell_plus: 0.009368323835076141
    elasticity: 0.1739848891246914
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 2.9408343156887007
    cell_plus: 7.084254638644171
    elasticity: 0.8791813429375845
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.018955069064011426
    cell_plus: 0.05170042668610908
    elasticity: 1.0033946420574007
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.03376300286164547
    cell_plus: 0.15260946955997226
    elasticity: 1.5085165586128053
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.04883337453887232
    cell_plus: 0.03520015466831623
    elasticity: -0.327363507007435
    how: from 0
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 5.682077457166042
    cell_plus: 5.687215819259161
    elasticity: 0.004957734214244638
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.3576033147266154
    cell_plus: 0.36142501175877256
    elasticity: 0.0583050698435259
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 2.926193641961778
    cell_plus: 3.278962197434913
    elasticity: 0.6243062583920197
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 2.479574340549877
    cell_plus: 2.5326620526924906
    elasticity: 0.1161905158809344
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.03676685593625633
    cell_plus: 0.04171237596638653
    elasticity: 0.6921895979830662
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.042490497580425696
    cell_plus: 0.04670278094982395
    elasticity: 0.5184425211285362
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.08679987606827151
    cell_plus: 0.08689198400257865
    elasticity: 0.005817141022540148
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.007853721320656525
    cell_plus: 0.007890850114620934
    elasticity: 0.025868591274335134
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 2.7785835588315777
    cell_plus: 3.103204752397673
    elasticity: 0.6060395923013955
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.017946626888240006
    cell_plus: 0.019958328200004663
    elasticity: 0.5827304875131571
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.031915352829789335
    cell_plus: 0.03562046005467072
    elasticity: 0.6024137869051482
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.04876438885608617
    cell_plus: 0.048910217615435785
    elasticity: 0.016377733830497607
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 5.781209928277328
    cell_plus: 5.588878662604855
    elasticity: -0.16860618754752715
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.35881274570638166
    cell_plus: 0.3602032110781959
    elasticity: 0.01927383915270815
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.1010894052116758
    cell_plus: 3.102560688285005
    elasticity: 0.002363714353304485
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.5053396380205237
    cell_plus: 2.50543044091013
    elasticity: 0.00018060976755971797
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.03910310681047896
    cell_plus: 0.039371105418087186
    elasticity: 0.03403715882931747
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.04468611129582392
    cell_plus: 0.0445044398320964
    elasticity: -0.02030086336821211
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08840941569297278
    cell_plus: 0.0852992752096825
    elasticity: -0.17846411877503635
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.00781730334375596
    cell_plus: 0.007927843196658044
    elasticity: 0.06997217128397382
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.9408343156887007
    cell_plus: 2.9408343156887007
    elasticity: 0
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.018955069064011426
    cell_plus: 0.018955069064011426
    elasticity: 0
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.033706749204163965
    cell_plus: 0.033782122036084376
    elasticity: 0.011130864316761701
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.04883281255306529
    cell_plus: 0.048833618536477254
    elasticity: 8.224828014826958e-05
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 5.684501110837758
    cell_plus: 5.684748492892692
    elasticity: 0.00021686148705607806
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.36265633463320057
    cell_plus: 0.35637202000365914
    elasticity: -0.08711019817290223
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.1034719881292836
    cell_plus: 3.1010513497137118
    elasticity: -0.0038883697935566948
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 2.5051155177506197
    cell_plus: 2.5056205422396167
    elasticity: 0.0010045162166541337
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.03923507893086891
    cell_plus: 0.03923507893086891
    elasticity: 0
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.044595029674020126
    cell_plus: 0.044595029674020126
    elasticity: 0
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.08684546985435855
    cell_plus: 0.0868455040293869
    elasticity: 1.961000358495651e-06
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.007942187089976481
    cell_plus: 0.0078024351654650236
    elasticity: -0.08846734574067962
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 2.941468551465332
    cell_plus: 2.940229829339634
    elasticity: -0.002099022971514791
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.018874226595521904
    cell_plus: 0.01903389969278831
    elasticity: 0.04198054178451148
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.033800280409395735
    cell_plus: 0.03372525547396523
    elasticity: -0.011073471938923107
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.04887607327389004
    cell_plus: 0.04879461882725487
    elasticity: -0.008311830399749856
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 5.683982887905029
    cell_plus: 5.685119247884209
    elasticity: 0.00099617537831421
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.3594962564500907
    cell_plus: 0.3595282852966129
    elasticity: 0.00044395977697970845
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.1024274972922434
    cell_plus: 3.1021193883825937
    elasticity: -0.0004949259513646207
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 2.505518201816406
    cell_plus: 2.5052383204722557
    elasticity: -0.0005566941926537581
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.039247619713730426
    cell_plus: 0.03922494054361414
    elasticity: -0.002880417152476622
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.0446104315476428
    cell_plus: 0.04458215698830235
    elasticity: -0.003159461964423311
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.08684086364161497
    cell_plus: 0.08684917573561086
    elasticity: 0.00047695957563881233
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.007872868962860205
    cell_plus: 0.007871702739834122
    elasticity: -0.0007382386888559028
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 2.9410172526085425
    cell_plus: 2.940708214848122
    elasticity: -0.0005236641442293182
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.018959038420896284
    cell_plus: 0.01894978989817815
    elasticity: -0.0024315211675350217
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.03376378060111319
    cell_plus: 0.03375990043988796
    elasticity: -0.0005727165087782139
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.04883253847474162
    cell_plus: 0.0488334287106543
    elasticity: 9.084643610276865e-05
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 4.120933311832249
    minus: 3.708839980649024
    plus: 4.533026643015474
    cell_minus: 5.08017694854522
    cell_plus: 6.280004159463398
    elasticity: 1.056579531714764
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 4.120933311832249
    minus: 3.708839980649024
    plus: 4.533026643015474
    cell_minus: 0.3301165199901829
    cell_plus: 0.38853989027068064
    elasticity: 0.8120276794919599
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.019500617148538076
    minus: 0.017550555433684268
    plus: 0.021450678863391883
    cell_minus: 3.10201197701806
    cell_plus: 3.10253846371319
    elasticity: 0.0008457132248280869
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.019500617148538076
    minus: 0.017550555433684268
    plus: 0.021450678863391883
    cell_minus: 2.503322108866015
    cell_plus: 2.50744536056186
    elasticity: 0.008201281803203285
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 4.120933311832249
    minus: 3.708839980649024
    plus: 4.533026643015474
    cell_minus: 0.040378114582534014
    cell_plus: 0.038096213992913026
    elasticity: -0.2898929156861813
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 4.120933311832249
    minus: 3.708839980649024
    plus: 4.533026643015474
    cell_minus: 0.04411441854090631
    cell_plus: 0.045078693101495225
    elasticity: 0.10775374049789942
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 4.120933311832249
    minus: 3.708839980649024
    plus: 4.533026643015474
    cell_minus: 0.07741596057564
    cell_plus: 0.09635147774812457
    elasticity: 1.0903922130041244
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 4.120933311832249
    minus: 3.708839980649024
    plus: 4.533026643015474
    cell_minus: 0.00754726707714394
    cell_plus: 0.008212590233329384
    elasticity: 0.42100242727030013
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.019500617148538076
    minus: 0.017550555433684268
    plus: 0.021450678863391883
    cell_minus: 2.940825677619173
    cell_plus: 2.940825455211258
    elasticity: -3.768747294676989e-07
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.019500617148538076
    minus: 0.017550555433684268
    plus: 0.021450678863391883
    cell_minus: 0.01895549421981393
    cell_plus: 0.018954519325326033
    elasticity: -0.00025630065450793775
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.019500617148538076
    minus: 0.017550555433684268
    plus: 0.021450678863391883
    cell_minus: 0.03376211368143233
    cell_plus: 0.03376228222182629
    elasticity: 2.4876503427437883e-05
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.019500617148538076
    minus: 0.017550555433684268
    plus: 0.021450678863391883
    cell_minus: 0.04882807768512723
    cell_plus: 0.04883836250785603
    elasticity: 0.0010495363710772017
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 5.676509770529241
    cell_plus: 5.691124847288585
    elasticity: 0.012813780311915605
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.35795160229288864
    cell_plus: 0.36077591471274933
    elasticity: 0.0391648744505637
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.1035632846086814
    cell_plus: 3.100708664724612
    elasticity: -0.004585677739909615
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 2.431951988525124
    cell_plus: 2.569305655959645
    elasticity: 0.27378919054597256
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.03843350589170672
    cell_plus: 0.03991129279671547
    elasticity: 0.18801790088854178
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.04341956627327085
    cell_plus: 0.04555205151802968
    elasticity: 0.23892619745190893
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.0867483548896456
    cell_plus: 0.08692432032740043
    elasticity: 0.010098155838588519
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.007806179510707833
    cell_plus: 0.007925852113502246
    elasticity: 0.07581660669980338
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 2.9386542363452164
    cell_plus: 2.942599989020986
    elasticity: 0.006686610283985162
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.019144543327484925
    cell_plus: 0.018789495782810153
    elasticity: -0.09328593054626741
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.03374538921022995
    cell_plus: 0.033779937739066374
    elasticity: 0.005099280953780487
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.04721459149282692
    cell_plus: 0.05025007983217764
    elasticity: 0.31050447540566434
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 5.684629842009599
    cell_plus: 5.684629842009599
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.35951386853409534
    cell_plus: 0.35951386853409534
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.1139176613792614
    cell_plus: 3.091534872392819
    elasticity: -0.035949153273318504
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 2.5042496301364516
    cell_plus: 2.506483879140831
    elasticity: 0.004444023387897768
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.03923507893086891
    cell_plus: 0.03923507893086891
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.044595029674020126
    cell_plus: 0.044595029674020126
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.08684546398103156
    cell_plus: 0.08684546398103156
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.00787229241120427
    cell_plus: 0.00787229241120427
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 2.9529551599359203
    cell_plus: 2.928924923951828
    elasticity: -0.04071836450039805
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.0190060828356991
    cell_plus: 0.0189042846922446
    elasticity: -0.02676263965151953
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.03366058588033564
    cell_plus: 0.03377091419588798
    elasticity: 0.01630686943494788
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.048834313825837035
    cell_plus: 0.048833477371404456
    elasticity: -8.535657114657944e-05
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 5.684629842009599
    cell_plus: 5.684629842009599
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.35951386853409534
    cell_plus: 0.35951386853409534
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.102279582924588
    cell_plus: 3.102279582924588
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 2.50542285793831
    cell_plus: 2.50542285793831
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.03923507893086891
    cell_plus: 0.03923507893086891
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.044595029674020126
    cell_plus: 0.044595029674020126
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.08684546398103156
    cell_plus: 0.08684546398103156
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.00787229241120427
    cell_plus: 0.00787229241120427
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 2.9408343156887007
    cell_plus: 2.9408343156887007
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.018955069064011426
    cell_plus: 0.018955069064011426
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.03376300286164547
    cell_plus: 0.03376300286164547
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.04883337453887232
    cell_plus: 0.04883337453887232
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 5.663171138524923
    cell_plus: 5.693669505219808
    elasticity: 0.02676493134892128
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.3583645959730359
    cell_plus: 0.36000904701006364
    elasticity: 0.022814836233926602
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.102279582924588
    cell_plus: 3.102279582924588
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 2.50542285793831
    cell_plus: 2.50542285793831
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.03923433033596716
    cell_plus: 0.03927043669665411
    elasticity: 0.00458388546471125
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.04459663843162048
    cell_plus: 0.044594140868930904
    elasticity: -0.0002790888456386982
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.08684770416595922
    cell_plus: 0.08684488120469136
    elasticity: -0.00016198309017720835
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.007873536328287615
    cell_plus: 0.007871626739134293
    elasticity: -0.0012087564883934534
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 2.9408343156887007
    cell_plus: 2.9408343156887007
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.018955069064011426
    cell_plus: 0.018955069064011426
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.03376300286164547
    cell_plus: 0.03376300286164547
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.04883337453887232
    cell_plus: 0.04883337453887232
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 5.684629842009599
    cell_plus: 5.684629842009599
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.35951386853409534
    cell_plus: 0.35951386853409534
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.1016674269333286
    cell_plus: 3.102275066004138
    elasticity: 0.0009761666555621725
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 2.4986065973394997
    cell_plus: 2.505422648487942
    elasticity: 0.013575608652488401
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.03923507893086891
    cell_plus: 0.03923507893086891
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.044595029674020126
    cell_plus: 0.044595029674020126
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.08684546398103156
    cell_plus: 0.08684546398103156
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.00787229241120427
    cell_plus: 0.00787229241120427
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 2.9408343156887007
    cell_plus: 2.9408343156887007
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.018955069064011426
    cell_plus: 0.018955069064011426
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.03376300286164547
    cell_plus: 0.03376300286164547
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.04883337453887232
    cell_plus: 0.04883337453887232
    elasticity: 0
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 5.132024027870557
    cell_plus: 6.22248591147574
    elasticity: 0.9601270478220871
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.3281486852399758
    cell_plus: 0.39011221967492477
    elasticity: 0.8619476090531104
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 3.0920149453259693
    cell_plus: 3.112082026805125
    elasticity: 0.03223689399036015
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 2.321279839337316
    cell_plus: 2.686579449251363
    elasticity: 0.7283082139608064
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
    cell_minus: 0.07825527054926185
    cell_plus: 0.0954365678133105
    elasticity: 0.9891112030602283
    how: central
  - key: control.c_V
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.007129941339766212
    cell_plus: 0.008616186960580578
    elasticity: 0.9435340385089167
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
    cell_minus: 0.03376315057208799
    cell_plus: 0.03376218773601212
    elasticity: -0.00014211228595428283
    how: central
  - key: control.c_V
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.025
    minus: 0.022500000000000003
    plus: 0.027500000000000004
    cell_minus: 0.04412807078586612
    cell_plus: 0.05354856907282592
    elasticity: 0.964231319621404
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 5.685926590699069
    cell_plus: 5.683282481004237
    elasticity: -0.002317903030569135
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.3276565548455356
    cell_plus: 0.39136233785589375
    elasticity: 0.8853702072680806
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 3.0850683406304733
    cell_plus: 3.1150255320128424
    elasticity: 0.048156204322497065
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 2.5022332232241866
    cell_plus: 2.5061145351093885
    elasticity: 0.007723785283170416
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.03923507893086891
    cell_plus: 0.03923507893086891
    elasticity: 0
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.044595029674020126
    cell_plus: 0.044595029674020126
    elasticity: 0
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.08684557405671023
    cell_plus: 0.08684539893529081
    elasticity: -1.0048657884183892e-05
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.007129923788408568
    cell_plus: 0.008616209192830725
    elasticity: 0.9435591638998666
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 2.9274601806113494
    cell_plus: 2.951888935440088
    elasticity: 0.0414114674734745
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 0.01897268945478589
    cell_plus: 0.018931478680743078
    elasticity: -0.010836025363680368
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 0.03363561229314959
    cell_plus: 0.03383431132950327
    elasticity: 0.029351671470483304
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.5
    minus: 0.45
    plus: 0.55
    cell_minus: 0.04877360156967545
    cell_plus: 0.04889531760213659
    elasticity: 0.012420459707807993
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 5.138860484995914
    cell_plus: 6.1995055703488005
    elasticity: 0.9350552274617578
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.3296756989989063
    cell_plus: 0.38787095747356376
    elasticity: 0.8100996467941443
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.8016894427225423
    cell_plus: 3.3495882709471956
    elasticity: 0.8900892382481952
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.5324487793918062
    cell_plus: 2.4837193587502475
    elasticity: -0.09682307353253779
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.03891404950991419
    cell_plus: 0.03841882059872858
    elasticity: -0.06382544310538846
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.041053553875314126
    cell_plus: 0.04754111772790773
    elasticity: 0.7311359846250887
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.08746976911441973
    cell_plus: 0.0860340533659944
    elasticity: -0.08247367929064645
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 26
    minus: 23.400000000000002
    plus: 28.6
    cell_minus: 0.008155695735647192
    cell_plus: 0.007547170971708018
    elasticity: -0.3864229350748092
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.6612244068749398
    cell_plus: 3.170822552136306
    elasticity: 0.8730956643806078
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.01735461832175245
    cell_plus: 0.01931224584385254
    elasticity: 0.5326175676664032
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.03673105228638915
    cell_plus: 0.031111090145191516
    elasticity: -0.8275157284185148
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.053849052158182344
    cell_plus: 0.0445690124770147
    elasticity: -0.9425689757743615
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 5.650812595225202
    cell_plus: 5.694744310509951
    elasticity: 0.03859229023921083
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.3548002414918998
    cell_plus: 0.36317905272047163
    elasticity: 0.11631513861482626
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.588644408843583
    cell_plus: 3.606640675908005
    elasticity: 1.6526699786749854
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.4838026363012227
    cell_plus: 2.5121494519628365
    elasticity: 0.056550534638856835
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0352351521102578
    cell_plus: 0.0423034378121487
    elasticity: 0.9110654183575674
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.038798924329552203
    cell_plus: 0.05006826140911754
    elasticity: 1.2707125929214014
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08677890391621414
    cell_plus: 0.08664828038920064
    elasticity: -0.0075067223847644984
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.007692816445214293
    cell_plus: 0.007939976942562396
    elasticity: 0.15758856571061544
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.4629684560322866
    cell_plus: 3.4085131157118354
    elasticity: 1.6191145751686957
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.015938462635233488
    cell_plus: 0.021258000567477706
    elasticity: 1.4351776646121803
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.03054642318718298
    cell_plus: 0.0367230001382765
    elasticity: 0.9177008479268407
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.04851004725635316
    cell_plus: 0.04905786979455434
    elasticity: 0.055960742227585035
    how: central
