# Written by vfsim 0.2.0 calibrate from sensitivity.yaml. Scenarios read `shared` and their experiment's values through
# `calibration: {file, experiment}`; residuals and checks are what the fit gave (mean over seeds [1, 2, 3]).
kind: fit
command: vfsim calibrate scenarios/paper/sensitivity.yaml -j 2 --write
objective: 0.9710741960456768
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
    sim: 3.2238704913938343
    sim_std: 0.01426243285415466
    ratio: 0.49919025291781527
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: none
    metric: mean_ori_deg
    target: 0.3044
    sim: 0.6072050840840713
    sim_std: 0.005415855257039241
    ratio: 1.9947604601973432
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_pos_mm
    target: 3.1758
    sim: 3.3134837356571376
    sim_std: 0.02045769300129765
    ratio: 1.0433540322618355
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: none
    metric: mean_ori_deg
    target: 2.4977
    sim: 2.756874518331707
    sim_std: 0.04215393690882231
    ratio: 1.1037652713823547
    completed: true
checks:
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_pos_mm
    target: 0.1006
    sim: 0.08717264278198456
    sim_std: 0.003299409781009431
    ratio: 0.8665272642344389
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.3492
    sim: 0.0018997226134664733
    sim_std: 6.461531551813938e-05
    ratio: 0.005440213669720714
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.1012
    sim: 0.09095967716260986
    sim_std: 0.0007534485996329845
    ratio: 0.898811039156224
    completed: true
  - experiment: translational
    scenario: translational.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0831
    sim: 0.04924308245662398
    sim_std: 0.0014719462580552996
    ratio: 0.5925762028474607
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_pos_mm
    target: 3.4864
    sim: 0.6773465650425464
    sim_std: 0.018259660999001535
    ratio: 0.1942825163614463
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: manual
    metric: mean_ori_deg
    target: 0.044
    sim: 0.021392796825489748
    sim_std: 0.010377914689368958
    ratio: 0.48619992785203975
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_pos_mm
    target: 0.435
    sim: 0.07897112188687984
    sim_std: 0.0009269624313390365
    ratio: 0.18154280893535596
    completed: true
  - experiment: pivot
    scenario: pivot.yaml
    name: autonomous
    metric: mean_ori_deg
    target: 0.0495
    sim: 0.06863119018123028
    sim_std: 0.0006217265024712486
    ratio: 1.3864886905299045
    completed: true
sensitivity:
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 3.238270219825866
    cell_plus: 3.212090887979963
    elasticity: -0.04045041246861584
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.610435940609929
    cell_plus: 0.604564769641875
    elasticity: -0.04816123506456381
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 3.1806168972028943
    cell_plus: 3.4403040527136155
    elasticity: 0.3911118357683324
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 2.792829425220337
    cell_plus: 2.727330600228789
    elasticity: -0.11826282894017066
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.09178739922982226
    cell_plus: 0.08365331218125548
    elasticity: -0.4624193001338181
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.002100464543349742
    cell_plus: 0.0017361471122250595
    elasticity: -0.9492675362147233
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.09145661451256393
    cell_plus: 0.09056820657393562
    elasticity: -0.04864422696808515
    how: central
  - key: servo.bandwidth_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.04948542379429846
    cell_plus: 0.049062334199368875
    elasticity: -0.042789213578850314
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.5595672372949716
    cell_plus: 0.5774090179900125
    elasticity: 0.15641143256222792
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.01808567783110637
    cell_plus: 0.013604886245030432
    elasticity: -1.4186990950582092
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.08203712581365946
    cell_plus: 0.07661332266082542
    elasticity: -0.3408614883721236
    how: central
  - key: servo.bandwidth_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 120
    minus: 108
    plus: 132
    cell_minus: 0.06996609677811204
    cell_plus: 0.06755282455149773
    elasticity: -0.17491799255928622
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 3.238246326995269
    cell_plus: 3.212105718418377
    elasticity: -0.0403906361621502
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.6104342805251385
    cell_plus: 0.6045655993481396
    elasticity: -0.04814084388430803
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 3.1810079027928677
    cell_plus: 3.4399831902403553
    elasticity: 0.3900344666540145
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 2.7927329671294423
    cell_plus: 2.727389080256168
    elasticity: -0.11798386267281898
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.09177674373298661
    cell_plus: 0.08365585043810915
    elasticity: -0.46168955861548633
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.002098127885261185
    cell_plus: 0.0017375065983632843
    elasticity: -0.9398201735925761
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.09145615214353368
    cell_plus: 0.09056886051367412
    elasticity: -0.04858305207161752
    how: central
  - key: servo.integral_corner_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.04949602531536428
    cell_plus: 0.04905487961163648
    elasticity: -0.04461391938242778
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.5909197575966306
    cell_plus: 0.5784913415238072
    elasticity: -0.10592804686512805
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.017804542340514415
    cell_plus: 0.013658943619567536
    elasticity: -1.3208659814674086
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.08199758264692646
    cell_plus: 0.07663942747611399
    elasticity: -0.33676119687067757
    how: central
  - key: servo.integral_corner_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 7.528231515958957
    minus: 6.775408364363062
    plus: 8.281054667554853
    cell_minus: 0.06993883530959817
    cell_plus: 0.06756791851518652
    elasticity: -0.1718625955112402
    how: central
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.2238704913938343
    cell_plus: 3.158303757685248
    elasticity: -0.020547555739095193
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.6072050840840711
    cell_plus: 0.6051752840936209
    elasticity: -0.0033484572008349064
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 3.313483735657137
    cell_plus: 5.944162202625786
    elasticity: 0.5844094714808096
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 2.7568745183317076
    cell_plus: 2.9077569445414375
    elasticity: 0.053284357359395636
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.08717264278198456
    cell_plus: 0.11134761740468058
    elasticity: 0.2447664439937639
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.0018997226134664733
    cell_plus: 0.002700821881429231
    elasticity: 0.3518482446171772
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.09095967716260984
    cell_plus: 0.0909846136119372
    elasticity: 0.00027411082125569316
    how: from 0
  - key: servo.velocity_scale_error
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.04924308245662398
    cell_plus: 0.04954181112629418
    elasticity: 0.006048082240955128
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.6773465650425464
    cell_plus: 1.6572694736962454
    elasticity: 0.8947435768179328
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.02139279682548975
    cell_plus: 0.050193302871461815
    elasticity: 0.8528273404362867
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.07897112188687984
    cell_plus: 0.18006252731316263
    elasticity: 0.8242219246286646
    how: from 0
  - key: servo.velocity_scale_error
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0
    minus: 0
    plus: 0.01
    cell_minus: 0.06863119018123028
    cell_plus: 0.07069259544085967
    elasticity: 0.029593736555575862
    how: from 0
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 3.2182214902187787
    cell_plus: 3.229575109499622
    elasticity: 0.019315921071759935
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.6055880236573243
    cell_plus: 0.6088194368342901
    elasticity: 0.029189124247497516
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 3.3730347671227356
    cell_plus: 3.263674663106484
    elasticity: -0.18077459540772936
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 2.7328661772476566
    cell_plus: 2.7808288319716845
    elasticity: 0.09542527136209478
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.08380689412603888
    cell_plus: 0.09069067558771526
    elasticity: 0.4329673096616577
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.0018900316551110855
    cell_plus: 0.0019092073700515582
    elasticity: 0.05536695130820263
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.09077555209549998
    cell_plus: 0.09114489981273387
    elasticity: 0.022271345993387613
    how: central
  - key: loop.command_delay_steps
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.049179300316494375
    cell_plus: 0.04930717842378426
    elasticity: 0.01424333893318366
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.6103897597152704
    cell_plus: 0.7005725938091523
    elasticity: 0.7558090813377537
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.014334149400783763
    cell_plus: 0.018204428984987395
    elasticity: 1.3109813187270178
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.0791271354270396
    cell_plus: 0.07888238453725975
    elasticity: -0.016991563706478405
    how: central
  - key: loop.command_delay_steps
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 11
    minus: 10
    plus: 12
    cell_minus: 0.06812188697654616
    cell_plus: 0.06914041645653103
    elasticity: 0.0813995993378481
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.255933596109628
    cell_plus: 3.1920110397765833
    elasticity: -0.09880822614997453
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.6068754999634748
    cell_plus: 0.6075451705026157
    elasticity: 0.005495891200481545
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.421019030921357
    cell_plus: 3.208682698335816
    elasticity: -0.3193191224936713
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.7480395094978416
    cell_plus: 2.7656661529011033
    elasticity: 0.03186203860253258
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08716543396861336
    cell_plus: 0.08718045762183306
    elasticity: 0.0008588352744328924
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0018851160475068746
    cell_plus: 0.0019134436424890213
    elasticity: 0.07432669811027892
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.09192808986669682
    cell_plus: 0.08999681867770487
    elasticity: -0.10580676866111799
    how: central
  - key: control.deadband.force_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.049075719868590044
    cell_plus: 0.04941156742892538
    elasticity: 0.03398675850066761
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.6674848428648485
    cell_plus: 0.606416217201279
    elasticity: -0.47814707125356676
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.016773719128007968
    cell_plus: 0.014036909413011925
    elasticity: -0.8876387079788657
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.07996824549832066
    cell_plus: 0.07798585572910967
    elasticity: -0.1250912651058025
    how: central
  - key: control.deadband.force_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.06863123515240092
    cell_plus: 0.0686312879672592
    elasticity: 3.834865891465239e-06
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.223728734111735
    cell_plus: 3.224012359863627
    elasticity: 0.0004384136930613545
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.6103995257441569
    cell_plus: 0.6040096515440235
    elasticity: -0.05244176685552928
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 3.3064802775703974
    cell_plus: 3.3204271943596626
    elasticity: 0.020975580272092342
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 2.762256498100417
    cell_plus: 2.751440224350468
    elasticity: -0.019551559005950264
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.08717026142093547
    cell_plus: 0.08717500996247225
    elasticity: 0.00027145391422550607
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.0018996227129522327
    cell_plus: 0.0018998215176216709
    elasticity: 0.0005214978794093499
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.09095929740016946
    cell_plus: 0.0909601545654667
    elasticity: 4.696036685158305e-05
    how: central
  - key: control.deadband.torque_Nm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.049506474508258985
    cell_plus: 0.04897983351646906
    elasticity: -0.05329530869225835
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.5898260766029727
    cell_plus: 0.5938091438430882
    elasticity: 0.033538793655545025
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.015446113516929037
    cell_plus: 0.015088862970578215
    elasticity: -0.11661144276403636
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.07896265233784507
    cell_plus: 0.07897824530369706
    elasticity: 0.0009839661700551962
    how: central
  - key: control.deadband.torque_Nm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.05
    minus: 0.045000000000000005
    plus: 0.05500000000000001
    cell_minus: 0.06886503519803411
    cell_plus: 0.0683875991503366
    elasticity: -0.0346690793561885
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.2233510204541425
    cell_plus: 3.2243222266753624
    elasticity: 0.0015012550402447706
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.6071543163500587
    cell_plus: 0.6072484216097586
    elasticity: 0.0007723198561356893
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 3.313154776554496
    cell_plus: 3.313707859265085
    elasticity: 0.0008318176955154933
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 2.7568777190566784
    cell_plus: 2.756876163722944
    elasticity: -2.811397504036318e-06
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.08724333561060645
    cell_plus: 0.08711678251673723
    elasticity: -0.0072338871342299115
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.0019013648674714775
    cell_plus: 0.001897732954717615
    elasticity: -0.009527985843715267
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.0909551474311478
    cell_plus: 0.09096329500175755
    elasticity: 0.00044637251359432224
    how: central
  - key: sensor.lowpass_hz
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.04925444069338941
    cell_plus: 0.04923446572628187
    elasticity: -0.002021365287638565
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.7098637827556078
    cell_plus: 0.5766075953106404
    elasticity: -1.036081218420386
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.020649128608546074
    cell_plus: 0.015438900015843448
    elasticity: -1.4490547319430678
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.07897224679549368
    cell_plus: 0.07896871556465064
    elasticity: -0.00022283190296855206
    how: central
  - key: sensor.lowpass_hz
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 15
    minus: 13.5
    plus: 16.5
    cell_minus: 0.06863077314140636
    cell_plus: 0.0686314260385472
    elasticity: 4.740671406996872e-05
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 2.900647732383851
    cell_plus: 3.548201108904122
    elasticity: 1.0041659379287278
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.5558862464412765
    cell_plus: 0.6589875390988827
    elasticity: 0.847861440564935
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 2.836328594110562
    cell_plus: 3.858379634426187
    elasticity: 1.5335415243688777
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 2.6228590411407726
    cell_plus: 2.889614554189713
    elasticity: 0.48267217527929485
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.08824265401588248
    cell_plus: 0.08611027709422582
    elasticity: -0.12189963794315672
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.0019984753043132816
    cell_plus: 0.0018097369251712776
    elasticity: -0.49435744590596
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.08189414985299986
    cell_plus: 0.10008683078161285
    elasticity: 0.9997003231568234
    how: central
  - key: hand.effort.bias_N
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.04721311398906316
    cell_plus: 0.05136606383662939
    elasticity: 0.42012125796696254
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.6616327801082978
    cell_plus: 0.6210022133690244
    elasticity: -0.31582111640751337
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.011237212905746861
    cell_plus: 0.024087327736503097
    elasticity: 3.7995335033398847
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.07286086135776731
    cell_plus: 0.08556875100393596
    elasticity: 0.8011560639567447
    how: central
  - key: hand.effort.bias_N
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 6.445205279668934
    minus: 5.800684751702041
    plus: 7.089725807635828
    cell_minus: 0.06308187706124263
    cell_plus: 0.07420478624031145
    elasticity: 0.8092618297697024
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.210956898695836
    cell_plus: 3.2354977131153326
    elasticity: 0.03794164706393135
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.6031679098845151
    cell_plus: 0.6108904955516081
    elasticity: 0.06339792619959034
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 3.41071961232052
    cell_plus: 3.2356622835615476
    elasticity: -0.262567822757052
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 2.833078254556232
    cell_plus: 2.68794820522364
    elasticity: -0.2620496693121283
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.08359363150900274
    cell_plus: 0.09022819237042314
    elasticity: 0.38059664360410633
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.001837907067860544
    cell_plus: 0.0019475954202225613
    elasticity: 0.2888714398118875
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.0906104824154023
    cell_plus: 0.09126270220811478
    elasticity: 0.03574153532278703
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.04836076483895561
    cell_plus: 0.050015605498900904
    elasticity: 0.16766885410206905
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.6148376168260689
    cell_plus: 0.6556880310103225
    elasticity: 0.32055960106547715
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.016027099476487824
    cell_plus: 0.015731304549965956
    elasticity: -0.09283049147899763
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.07888761484984931
    cell_plus: 0.07904026026042991
    elasticity: 0.00963321236439877
    how: central
  - key: hand.impedance.stiffness_N_per_m
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 300
    minus: 270
    plus: 330
    cell_minus: 0.06845177515401235
    cell_plus: 0.06879314609598715
    elasticity: 0.02479003863808093
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.2238704913938343
    cell_plus: 3.2238704913938343
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.6072050840840711
    cell_plus: 0.6072050840840711
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 3.323846322982272
    cell_plus: 3.3084883951721493
    elasticity: -0.02307878822715561
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 2.7645221637493536
    cell_plus: 2.750872511995953
    elasticity: -0.02466561237781588
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.08717264278198456
    cell_plus: 0.08717264278198456
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.0018997226134664733
    cell_plus: 0.0018997226134664733
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.09095967716260984
    cell_plus: 0.09095967716260984
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.04924308245662398
    cell_plus: 0.04924308245662398
    elasticity: 0
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.5645060164014803
    cell_plus: 0.6422337849133157
    elasticity: 0.6428509484078216
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.017035699032935146
    cell_plus: 0.014821637917372276
    elasticity: -0.6937881515256874
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.07983748213275889
    cell_plus: 0.07835213787719493
    elasticity: -0.09358536569504536
    how: central
  - key: hand.effort.wrist_share
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.8
    minus: 0.7200000000000001
    plus: 0.8800000000000001
    cell_minus: 0.06906345423165071
    cell_plus: 0.0683191547716125
    elasticity: -0.05399657746062678
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.223834933989295
    cell_plus: 3.223827835617852
    elasticity: -1.0972420593903329e-05
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.6074321988992354
    cell_plus: 0.6071556522993212
    elasticity: -0.0022692661650867895
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 3.313483735657137
    cell_plus: 3.313483735657137
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 2.7568745183317076
    cell_plus: 2.7568745183317076
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.08705778095912557
    cell_plus: 0.08715831839931876
    elasticity: 0.0057515596151546155
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.0018934638251785027
    cell_plus: 0.0019004522383801105
    elasticity: 0.01835850821411667
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.09097566870949929
    cell_plus: 0.09095552403061007
    elasticity: -0.001103568317854646
    how: central
  - key: hand.effort.max_lead_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.049287782441103024
    cell_plus: 0.049230843054686495
    elasticity: -0.00576023931500891
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.6773465650425464
    cell_plus: 0.6773465650425464
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.02139279682548975
    cell_plus: 0.02139279682548975
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.07897112188687984
    cell_plus: 0.07897112188687984
    elasticity: 0
    how: central
  - key: hand.effort.max_lead_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 100
    minus: 90
    plus: 110.00000000000001
    cell_minus: 0.06863119018123028
    cell_plus: 0.06863119018123028
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.2212628102192404
    cell_plus: 3.2262650654984726
    elasticity: 0.007732479009723868
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.6067528098626007
    cell_plus: 0.6076175435580459
    elasticity: 0.00709704140905985
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 3.224995499589671
    cell_plus: 3.4057006562718755
    elasticity: 0.27168459402596873
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 2.685734308932197
    cell_plus: 2.826194352733607
    elasticity: 0.25403250164290003
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.08718744129925637
    cell_plus: 0.08715910628558902
    elasticity: -0.0016197803206843707
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.0018994348833343822
    cell_plus: 0.001900068721348162
    elasticity: 0.0016626370920178458
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.09096877393201915
    cell_plus: 0.0909517683824992
    elasticity: -0.0009316546790818732
    how: central
  - key: hand.perception.threshold_mm
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.04927675304418861
    cell_plus: 0.04921007430740341
    elasticity: -0.0067476931124075355
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.6773465650425464
    cell_plus: 0.6773465650425464
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.02139279682548975
    cell_plus: 0.02139279682548975
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.07897112188687984
    cell_plus: 0.07897112188687984
    elasticity: 0
    how: central
  - key: hand.perception.threshold_mm
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 10
    minus: 9
    plus: 11
    cell_minus: 0.06863119018123028
    cell_plus: 0.06863119018123028
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.2238704913938343
    cell_plus: 3.2238704913938343
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.6072050840840711
    cell_plus: 0.6072050840840711
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 3.325499571541639
    cell_plus: 3.304081717286104
    elasticity: -0.03219863119280867
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 2.734226958213369
    cell_plus: 2.776578643398691
    elasticity: 0.07659672387115263
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.08717264278198456
    cell_plus: 0.08717264278198456
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.0018997226134664733
    cell_plus: 0.0018997226134664733
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.09095967716260984
    cell_plus: 0.09095967716260984
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.04924308245662398
    cell_plus: 0.04924308245662398
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.6773465650425464
    cell_plus: 0.6773465650425464
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.02139279682548975
    cell_plus: 0.02139279682548975
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.07897112188687984
    cell_plus: 0.07897112188687984
    elasticity: 0
    how: central
  - key: hand.perception.threshold_deg
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 5
    minus: 4.5
    plus: 5.5
    cell_minus: 0.06863119018123028
    cell_plus: 0.06863119018123028
    elasticity: 0
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 2.928115176041755
    cell_plus: 3.5189673993245605
    elasticity: 0.9159716234628462
    how: central
  - key: control.c_V
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 0.5528629756322068
    cell_plus: 0.6614048632217655
    elasticity: 0.893284223072805
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 2.976638302072617
    cell_plus: 3.6527053615878295
    elasticity: 1.0199471842828904
    how: central
  - key: control.c_V
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 2.6992459387600984
    cell_plus: 2.8017335508302845
    elasticity: 0.18570673086945907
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
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 0.0825716314510227
    cell_plus: 0.09937125308286184
    elasticity: 0.9228885681451285
    how: central
  - key: control.c_V
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 0.0446014939706885
    cell_plus: 0.05390232469101328
    elasticity: 0.9438660223230008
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
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 0.07366278622535068
    cell_plus: 0.08463580702629302
    elasticity: 0.6919779286184886
    how: central
  - key: control.c_V
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.015
    minus: 0.0135
    plus: 0.0165
    cell_minus: 0.06342914587330291
    cell_plus: 0.07384200947584574
    elasticity: 0.7574814723054358
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 3.226548432903003
    cell_plus: 3.2211900462094665
    elasticity: -0.008282716133863078
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.5525012042901373
    cell_plus: 0.6618700463196165
    elasticity: 0.9000497979908502
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 3.4737603017188152
    cell_plus: 3.1847187804693746
    elasticity: -0.4329166115682109
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 2.6437638789281928
    cell_plus: 2.853982228262885
    elasticity: 0.38127977974034305
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.08718188567526432
    cell_plus: 0.08716563245426019
    elasticity: -0.000929115515191116
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.0020954374720710623
    cell_plus: 0.0017384765607241623
    elasticity: -0.9306448978936626
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.09096616697916445
    cell_plus: 0.09095361087471798
    elasticity: -0.0006878932425171324
    how: central
  - key: control.c_U_angular
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.044600847754278916
    cell_plus: 0.05390303167814894
    elasticity: 0.9440035848578487
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.5906031345440118
    cell_plus: 0.701549939488256
    elasticity: 0.8578622279866434
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.010625271656226514
    cell_plus: 0.024009274173274642
    elasticity: 4.062401316674472
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.07922392153944392
    cell_plus: 0.07879377993880426
    elasticity: -0.027130188994087444
    how: central
  - key: control.c_U_angular
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 0.333
    minus: 0.2997
    plus: 0.36630000000000007
    cell_minus: 0.06280087085755355
    cell_plus: 0.07439333854222469
    elasticity: 0.8441564483596806
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 14
    minus: 12.6
    plus: 15.400000000000002
    cell_minus: 2.929336083859951
    cell_plus: 3.5116250003138014
    elasticity: 0.9034856243684286
    how: central
  - key: duration_s
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 14
    minus: 12.6
    plus: 15.400000000000002
    cell_minus: 0.5587374852102479
    cell_plus: 0.6552300483817527
    elasticity: 0.7938709967887749
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 3.1879955905916884
    cell_plus: 3.495935865483222
    elasticity: 0.45950274153867704
    how: central
  - key: duration_s
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 2.6710020132771004
    cell_plus: 2.8283023506252327
    elasticity: 0.2851585655790038
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 14
    minus: 12.6
    plus: 15.400000000000002
    cell_minus: 0.08909977474114411
    cell_plus: 0.08379586476702833
    elasticity: -0.30584010465263833
    how: central
  - key: duration_s
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 14
    minus: 12.6
    plus: 15.400000000000002
    cell_minus: 0.002073698084788338
    cell_plus: 0.0017410648186815373
    elasticity: -0.8712614292511113
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 14
    minus: 12.6
    plus: 15.400000000000002
    cell_minus: 0.09207782192402814
    cell_plus: 0.09006681584371264
    elasticity: -0.11004255883282374
    how: central
  - key: duration_s
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 14
    minus: 12.6
    plus: 15.400000000000002
    cell_minus: 0.05146563863912993
    cell_plus: 0.04736498772926568
    elasticity: -0.4137678082174613
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.5939055341832756
    cell_plus: 0.7018372546355508
    elasticity: 0.8321158822257905
    how: central
  - key: duration_s
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.01651757915435274
    cell_plus: 0.020281715801415707
    elasticity: 1.023042070006709
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.07898504624656982
    cell_plus: 0.07935793640038803
    elasticity: 0.02347085645316458
    how: central
  - key: duration_s
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 51
    minus: 45.9
    plus: 56.1
    cell_minus: 0.0701871349431434
    cell_plus: 0.0671712214013754
    elasticity: -0.2188666779214358
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.218139379805823
    cell_plus: 3.2260274178707
    elasticity: 0.012199681188210713
    how: central
  - key: hand.pace
    experiment: translational
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.6072125192384447
    cell_plus: 0.6068748185784293
    elasticity: -0.0027722221600951086
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 3.6473364211280077
    cell_plus: 3.1552991399920702
    elasticity: -0.722147532069915
    how: central
  - key: hand.pace
    experiment: pivot
    name: none
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 2.710317703299779
    cell_plus: 2.8069933208767472
    elasticity: 0.17465458089649977
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.08389716644148952
    cell_plus: 0.08901392648803759
    elasticity: 0.29501564685738946
    how: central
  - key: hand.pace
    experiment: translational
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0018663746040912498
    cell_plus: 0.0019098265750194488
    elasticity: 0.11468841888658496
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.09092815313435705
    cell_plus: 0.09088431843948057
    elasticity: -0.002402925827869727
    how: central
  - key: hand.pace
    experiment: translational
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.049241166360917334
    cell_plus: 0.049172912680496915
    elasticity: -0.0069121786052804
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.5149360214793308
    cell_plus: 0.6731845145539594
    elasticity: 1.3354057296877617
    how: central
  - key: hand.pace
    experiment: pivot
    name: manual
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.01655292586641467
    cell_plus: 0.01121953887036891
    elasticity: -1.9380312330162548
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_pos_mm
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.0761297750621943
    cell_plus: 0.08240312896238215
    elasticity: 0.3945965214141317
    how: central
  - key: hand.pace
    experiment: pivot
    name: autonomous
    metric: mean_ori_deg
    value: 1
    minus: 0.9
    plus: 1.1
    cell_minus: 0.06776035581051776
    cell_plus: 0.06820357759416044
    elasticity: 0.032489644191599644
    how: central
