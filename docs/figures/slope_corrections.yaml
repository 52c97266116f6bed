seeds:
- 0
- 1
- 2
hold_s: 3.0
level_holds:
- pp: 0
  seed: 0
  fell: false
  true_x_over_l: 0.7498184437465903
  gauge_x_over_l: 0.7506463035896211
  margin_min_m: 0.08482977829269434
- pp: 0
  seed: 1
  fell: false
  true_x_over_l: 0.7506203444932821
  gauge_x_over_l: 0.7504240514515377
  margin_min_m: 0.08471496254932427
- pp: 0
  seed: 2
  fell: false
  true_x_over_l: 0.7499916469059467
  gauge_x_over_l: 0.7499887690380413
  margin_min_m: 0.08485429530908829
- pp: 1
  seed: 0
  fell: false
  true_x_over_l: 1.003682038703288
  gauge_x_over_l: 1.0046842524561679
  margin_min_m: 0.014631708935022213
- pp: 1
  seed: 1
  fell: false
  true_x_over_l: 1.0036467382054992
  gauge_x_over_l: 1.0060193911699225
  margin_min_m: 0.014563490025685081
- pp: 1
  seed: 2
  fell: false
  true_x_over_l: 1.00341711664118
  gauge_x_over_l: 1.0039938395788042
  margin_min_m: 0.014803250816150436
- pp: 2
  seed: 0
  fell: false
  true_x_over_l: 1.0668878210796602
  gauge_x_over_l: 1.1275603641593144
  margin_min_m: 0.01037711857670107
- pp: 2
  seed: 1
  fell: false
  true_x_over_l: 1.0673795586581432
  gauge_x_over_l: 1.1264396108879193
  margin_min_m: 0.010396248420857372
- pp: 2
  seed: 2
  fell: false
  true_x_over_l: 1.0667002377060395
  gauge_x_over_l: 1.129183848945631
  margin_min_m: 0.010460262702113992
- pp: 3
  seed: 0
  fell: false
  true_x_over_l: 1.0476223982474258
  gauge_x_over_l: 0.9031068174282854
  margin_min_m: 0.02460413276390094
- pp: 3
  seed: 1
  fell: false
  true_x_over_l: 1.0484236003723566
  gauge_x_over_l: 0.9033841764752748
  margin_min_m: 0.02450479307294028
- pp: 3
  seed: 2
  fell: false
  true_x_over_l: 1.0480107656979067
  gauge_x_over_l: 0.9024266815391881
  margin_min_m: 0.024600123215796115
- pp: 4
  seed: 0
  fell: false
  true_x_over_l: 1.2495003858956126
  gauge_x_over_l: 1.2508527924625321
  margin_min_m: 0.08478397150361323
- pp: 4
  seed: 1
  fell: false
  true_x_over_l: 1.250114836528271
  gauge_x_over_l: 1.2504290930937179
  margin_min_m: 0.08479455326452491
- pp: 4
  seed: 2
  fell: false
  true_x_over_l: 1.249440136502688
  gauge_x_over_l: 1.2496850770260555
  margin_min_m: 0.08483408874097963
- pp: 5
  seed: 0
  fell: false
  true_x_over_l: 1.502795310613494
  gauge_x_over_l: 1.5048325229605808
  margin_min_m: 0.014802140426962027
- pp: 5
  seed: 1
  fell: false
  true_x_over_l: 1.5037842776950983
  gauge_x_over_l: 1.5051341076211255
  margin_min_m: 0.014948072129921695
- pp: 5
  seed: 2
  fell: false
  true_x_over_l: 1.5030083224423252
  gauge_x_over_l: 1.5020969063347027
  margin_min_m: 0.014754328398400064
- pp: 6
  seed: 0
  fell: false
  true_x_over_l: 1.5660524196098595
  gauge_x_over_l: 1.6282393794849548
  margin_min_m: 0.010269608616286674
- pp: 6
  seed: 1
  fell: false
  true_x_over_l: 1.5679510703028252
  gauge_x_over_l: 1.630751933398458
  margin_min_m: 0.010630384572403126
- pp: 6
  seed: 2
  fell: false
  true_x_over_l: 1.5666753786987468
  gauge_x_over_l: 1.6223162838667056
  margin_min_m: 0.010544849686577368
- pp: 7
  seed: 0
  fell: false
  true_x_over_l: 1.5471308505166537
  gauge_x_over_l: 1.4039416134096885
  margin_min_m: 0.024375574441389523
- pp: 7
  seed: 1
  fell: false
  true_x_over_l: 1.5483661007054912
  gauge_x_over_l: 1.4017149896421468
  margin_min_m: 0.024582377747857095
- pp: 7
  seed: 2
  fell: false
  true_x_over_l: 1.5477750050496555
  gauge_x_over_l: 1.4014555060761766
  margin_min_m: 0.024622679827371582
corrections:
- slope_deg: -10.0
  pp: 0
  method: torso
  reference_x_over_l: 0.7500001870356297
  uncorrected_x_over_l: 1.3280773239868209
  x_over_l: 0.7500001870356301
  d_hip_pair_deg: 22.622866984361945
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.622867000185675
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7495145385805706
    gauge_x_over_l: 0.7501502963816932
    margin_min_m: 0.08487020145045499
    margin_ratio: 1.0004765208465025
    level_margin_min_m: 0.08482977829269434
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7505308510629148
    gauge_x_over_l: 0.7506741949612444
    margin_min_m: 0.0847191090191053
    margin_ratio: 1.0000489461324924
    level_margin_min_m: 0.08471496254932427
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7498581286706263
    gauge_x_over_l: 0.7500386153560625
    margin_min_m: 0.08486733792505391
    margin_ratio: 1.000153706019455
    level_margin_min_m: 0.08485429530908829
- slope_deg: -10.0
  pp: 1
  method: torso
  reference_x_over_l: 1.003299988203997
  uncorrected_x_over_l: 1.5692278730833453
  x_over_l: 1.0032999882039972
  d_hip_pair_deg: 22.405379505340417
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 12.356301348211447
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0031523104801805
    gauge_x_over_l: 1.0037859077117672
    margin_min_m: 0.015039881767177795
    margin_ratio: 1.0278964565224904
    level_margin_min_m: 0.014631708935022213
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0033124891817424
    gauge_x_over_l: 1.0037414791499286
    margin_min_m: 0.014534725884661665
    margin_ratio: 0.9980249142909642
    level_margin_min_m: 0.014563490025685081
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0030623874809863
    gauge_x_over_l: 1.0012351677378601
    margin_min_m: 0.014820206875049775
    margin_ratio: 1.0011454280623848
    level_margin_min_m: 0.014803250816150436
- slope_deg: -10.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 1.6385314785299998
  x_over_l: 1.066600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 10.821133867604683
  d_right_ankle_deg: 10.821133867604921
  within_range: true
  feasible: true
  torso_tilt_deg: 10.821134064458
  swing_clearance_m: 0.03929048588051626
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0667730716262398
    gauge_x_over_l: 1.1280619769610614
    margin_min_m: 0.010319106984478882
    margin_ratio: 0.9944096627793734
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670802386399256
    gauge_x_over_l: 1.1247495966495693
    margin_min_m: 0.010412378751616961
    margin_ratio: 1.0015515530320753
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0662962480501714
    gauge_x_over_l: 1.1258082873398079
    margin_min_m: 0.010429266727549959
    margin_ratio: 0.9970367881336509
    level_margin_min_m: 0.010460262702113992
- slope_deg: -10.0
  pp: 3
  method: torso
  reference_x_over_l: 1.047899994312928
  uncorrected_x_over_l: 1.617471559444661
  x_over_l: 1.0478999943129277
  d_hip_pair_deg: 22.579976049717477
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 30.583119449290425
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0478033976629537
    gauge_x_over_l: 0.9044661817562027
    margin_min_m: 0.02446061539906806
    margin_ratio: 0.9941669407245499
    level_margin_min_m: 0.02460413276390094
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0476415740876397
    gauge_x_over_l: 0.916411973623585
    margin_min_m: 0.025092352495969254
    margin_ratio: 1.0239773264471184
    level_margin_min_m: 0.02450479307294028
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0466115881490383
    gauge_x_over_l: 0.9200150347010675
    margin_min_m: 0.024435802111881146
    margin_ratio: 0.9933203137856864
    level_margin_min_m: 0.024600123215796115
- slope_deg: -10.0
  pp: 4
  method: torso
  reference_x_over_l: 1.2500001870356297
  uncorrected_x_over_l: 1.8280773239868209
  x_over_l: 1.25000018703563
  d_hip_pair_deg: 22.622866984361945
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.622867000185675
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2494451883726039
    gauge_x_over_l: 1.251184309141442
    margin_min_m: 0.08484172208024794
    margin_ratio: 1.0006811496985872
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2499372234770292
    gauge_x_over_l: 1.250343418083907
    margin_min_m: 0.08481354202814126
    margin_ratio: 1.0002239384829013
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.249383802504238
    gauge_x_over_l: 1.2499376409407559
    margin_min_m: 0.08483955306390696
    margin_ratio: 1.0000644118774473
    level_margin_min_m: 0.08483408874097963
- slope_deg: -10.0
  pp: 5
  method: torso
  reference_x_over_l: 1.503299988203997
  uncorrected_x_over_l: 2.0692278730833453
  x_over_l: 1.503299988203997
  d_hip_pair_deg: 22.405379505340417
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 12.356301348211447
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5029498710565694
    gauge_x_over_l: 1.5148638399811591
    margin_min_m: 0.01443516846453317
    margin_ratio: 0.9752081826111838
    level_margin_min_m: 0.014802140426962027
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5042114430035265
    gauge_x_over_l: 1.507197968691121
    margin_min_m: 0.014988893934897657
    margin_ratio: 1.0027309076796767
    level_margin_min_m: 0.014948072129921695
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5027357768371017
    gauge_x_over_l: 1.505357240335207
    margin_min_m: 0.014720901980033192
    margin_ratio: 0.9977344669669616
    level_margin_min_m: 0.014754328398400064
- slope_deg: -10.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 2.13853147853
  x_over_l: 1.5666001070386921
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 10.821133867605038
  d_right_ankle_deg: 10.82113386760468
  within_range: true
  feasible: true
  torso_tilt_deg: 10.821134064458
  swing_clearance_m: 0.03929048588051648
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5661129121027608
    gauge_x_over_l: 1.6263693824041412
    margin_min_m: 0.010179246271475205
    margin_ratio: 0.9912009942941581
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5679177787660954
    gauge_x_over_l: 1.6316807434017775
    margin_min_m: 0.010689446939040781
    margin_ratio: 1.005555995292116
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5665585721758948
    gauge_x_over_l: 1.624645412034865
    margin_min_m: 0.010632911602788307
    margin_ratio: 1.0083511779521177
    level_margin_min_m: 0.010544849686577368
- slope_deg: -10.0
  pp: 7
  method: torso
  reference_x_over_l: 1.547899994312928
  uncorrected_x_over_l: 2.117471559444661
  x_over_l: 1.5478999943129284
  d_hip_pair_deg: 22.579976049717466
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 30.583119449290418
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5463118184879088
    gauge_x_over_l: 1.4090287963734314
    margin_min_m: 0.02508454495332983
    margin_ratio: 1.0290852842727873
    level_margin_min_m: 0.024375574441389523
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5481575265762977
    gauge_x_over_l: 1.4026685157364844
    margin_min_m: 0.024520852361699236
    margin_ratio: 0.997497175139487
    level_margin_min_m: 0.024582377747857095
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5463428411802786
    gauge_x_over_l: 1.4006688206688032
    margin_min_m: 0.02447385686518189
    margin_ratio: 0.9939558584511076
    level_margin_min_m: 0.024622679827371582
- slope_deg: -10.0
  pp: 2
  method: torso
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 1.6385314785299998
  x_over_l: 1.0666001070386923
  d_hip_pair_deg: 22.378175450185562
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.378175647038578
  swing_clearance_m: 0.04000174207286836
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0667227662565144
    gauge_x_over_l: 1.1268583913291523
    margin_min_m: 0.010469993435978306
    margin_ratio: 1.0089499660807346
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.066874104941179
    gauge_x_over_l: 1.1253034467913468
    margin_min_m: 0.010407149001688376
    margin_ratio: 1.001048511000289
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.066615871136189
    gauge_x_over_l: 1.1271647420725945
    margin_min_m: 0.010293489695011222
    margin_ratio: 0.9840565182871491
    level_margin_min_m: 0.010460262702113992
- slope_deg: -10.0
  pp: 6
  method: torso
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 2.13853147853
  x_over_l: 1.5666001070386923
  d_hip_pair_deg: 22.378175450185562
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.378175647038578
  swing_clearance_m: 0.04000174207286836
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5662383844803633
    gauge_x_over_l: 1.624540313502252
    margin_min_m: 0.010214681368938897
    margin_ratio: 0.9946514760785852
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5679616035260546
    gauge_x_over_l: 1.6309191822808387
    margin_min_m: 0.01067611233376903
    margin_ratio: 1.0043016093213235
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5666332860936028
    gauge_x_over_l: 1.6259394200799495
    margin_min_m: 0.010547345527789355
    margin_ratio: 1.0002366881734848
    level_margin_min_m: 0.010544849686577368
- slope_deg: -5.0
  pp: 0
  method: torso
  reference_x_over_l: 0.7500001870356297
  uncorrected_x_over_l: 1.0368263773528796
  x_over_l: 0.7500001870356298
  d_hip_pair_deg: 11.29708477637265
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.29708479219633
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7494634926890704
    gauge_x_over_l: 0.7503271758264061
    margin_min_m: 0.08483196335090193
    margin_ratio: 1.0000257581506349
    level_margin_min_m: 0.08482977829269434
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7506829131959346
    gauge_x_over_l: 0.7512616694509339
    margin_min_m: 0.08472810199433677
    margin_ratio: 1.000155101821651
    level_margin_min_m: 0.08471496254932427
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.749914667349659
    gauge_x_over_l: 0.7502302560872095
    margin_min_m: 0.08488590420240683
    margin_ratio: 1.0003725078760408
    level_margin_min_m: 0.08485429530908829
- slope_deg: -5.0
  pp: 1
  method: torso
  reference_x_over_l: 1.003299988203997
  uncorrected_x_over_l: 1.2840980492903467
  x_over_l: 1.003299988203997
  d_hip_pair_deg: 11.210612223952714
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 1.161534066827296
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0035612543001087
    gauge_x_over_l: 1.0180482175988308
    margin_min_m: 0.015131536324671598
    margin_ratio: 1.0341605612761342
    level_margin_min_m: 0.014631708935022213
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0035338791739745
    gauge_x_over_l: 1.004970878401296
    margin_min_m: 0.01476186015807617
    margin_ratio: 1.0136210573180764
    level_margin_min_m: 0.014563490025685081
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0036263401064704
    gauge_x_over_l: 1.005621724342734
    margin_min_m: 0.014839047618224736
    margin_ratio: 1.002418171692075
    level_margin_min_m: 0.014803250816150436
- slope_deg: -5.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 1.3503769352885566
  x_over_l: 1.066600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 5.407301915085488
  d_right_ankle_deg: 5.407301915085459
  within_range: true
  feasible: true
  torso_tilt_deg: 5.407302111939343
  swing_clearance_m: 0.039823759000849224
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0665412873586595
    gauge_x_over_l: 1.1285128589302456
    margin_min_m: 0.010374218291461745
    margin_ratio: 0.9997205115063601
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0671576395807705
    gauge_x_over_l: 1.1254232353682911
    margin_min_m: 0.010393935971334377
    margin_ratio: 0.9997775688470126
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0661977128830313
    gauge_x_over_l: 1.1277340965170977
    margin_min_m: 0.010490490264362115
    margin_ratio: 1.0028897517308064
    level_margin_min_m: 0.010460262702113992
- slope_deg: -5.0
  pp: 3
  method: torso
  reference_x_over_l: 1.047899994312928
  uncorrected_x_over_l: 1.3305059506760877
  x_over_l: 1.0478999943129281
  d_hip_pair_deg: 11.257540183553562
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 19.26068358312655
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0477291732948355
    gauge_x_over_l: 0.9021755701759248
    margin_min_m: 0.0245442648986864
    margin_ratio: 0.9975667557239661
    level_margin_min_m: 0.02460413276390094
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0477020725481383
    gauge_x_over_l: 0.9159763844761785
    margin_min_m: 0.02433989663060021
    margin_ratio: 0.9932708494273246
    level_margin_min_m: 0.02450479307294028
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.047323842165239
    gauge_x_over_l: 0.9045514478885666
    margin_min_m: 0.024527095423690345
    margin_ratio: 0.9970314054338201
    level_margin_min_m: 0.024600123215796115
- slope_deg: -5.0
  pp: 4
  method: torso
  reference_x_over_l: 1.2500001870356297
  uncorrected_x_over_l: 1.5368263773528796
  x_over_l: 1.2500001870356297
  d_hip_pair_deg: 11.29708477637265
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.29708479219633
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.249523672855059
    gauge_x_over_l: 1.2509242749854947
    margin_min_m: 0.08482726956605906
    margin_ratio: 1.0005106868866598
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.250055953224278
    gauge_x_over_l: 1.2508082046006586
    margin_min_m: 0.08479680336720366
    margin_ratio: 1.0000265359341152
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.249421614348952
    gauge_x_over_l: 1.2493072292088778
    margin_min_m: 0.08484999388607038
    margin_ratio: 1.0001874853060462
    level_margin_min_m: 0.08483408874097963
- slope_deg: -5.0
  pp: 5
  method: torso
  reference_x_over_l: 1.503299988203997
  uncorrected_x_over_l: 1.7840980492903467
  x_over_l: 1.503299988203997
  d_hip_pair_deg: 11.210612223952714
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 1.161534066827296
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5031232839783628
    gauge_x_over_l: 1.5112662731872173
    margin_min_m: 0.014889629298460404
    margin_ratio: 1.005910555431498
    level_margin_min_m: 0.014802140426962027
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5034603743555524
    gauge_x_over_l: 1.5030610880142443
    margin_min_m: 0.014950075924871218
    margin_ratio: 1.0001340503933958
    level_margin_min_m: 0.014948072129921695
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5028257060260275
    gauge_x_over_l: 1.5038406666167567
    margin_min_m: 0.014697970117775015
    margin_ratio: 0.9961802205357473
    level_margin_min_m: 0.014754328398400064
- slope_deg: -5.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 1.8503769352885566
  x_over_l: 1.566600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 5.407301915085459
  d_right_ankle_deg: 5.407301915085488
  within_range: true
  feasible: true
  torso_tilt_deg: 5.407302111939343
  swing_clearance_m: 0.039823759000849224
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5660615175292205
    gauge_x_over_l: 1.6275081641069862
    margin_min_m: 0.010323743189350783
    margin_ratio: 1.0052713375053317
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5677787400827157
    gauge_x_over_l: 1.6304326476044215
    margin_min_m: 0.010662745705972055
    margin_ratio: 1.003044210992417
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5663396986631548
    gauge_x_over_l: 1.6263799075613827
    margin_min_m: 0.010657283892320481
    margin_ratio: 1.0106624759086165
    level_margin_min_m: 0.010544849686577368
- slope_deg: -5.0
  pp: 7
  method: torso
  reference_x_over_l: 1.547899994312928
  uncorrected_x_over_l: 1.8305059506760877
  x_over_l: 1.5478999943129281
  d_hip_pair_deg: 11.257540183553562
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 19.26068358312655
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.546746068100458
    gauge_x_over_l: 1.4035174107988837
    margin_min_m: 0.024369084114339797
    margin_ratio: 0.9997337364473058
    level_margin_min_m: 0.024375574441389523
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.548332914910765
    gauge_x_over_l: 1.402787819009344
    margin_min_m: 0.024605562311058485
    margin_ratio: 1.000943137536946
    level_margin_min_m: 0.024582377747857095
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5474715802204873
    gauge_x_over_l: 1.4017061534183084
    margin_min_m: 0.024491973373003222
    margin_ratio: 0.9946916235241356
    level_margin_min_m: 0.024622679827371582
- slope_deg: -5.0
  pp: 2
  method: torso
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 1.3503769352885566
  x_over_l: 1.0666001070386921
  d_hip_pair_deg: 11.176469269264496
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.176469466117728
  swing_clearance_m: 0.04000174207286844
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0667496035440243
    gauge_x_over_l: 1.1264735623984181
    margin_min_m: 0.01045517377093457
    margin_ratio: 1.0075218562509973
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0672175615372987
    gauge_x_over_l: 1.1267975888557986
    margin_min_m: 0.010484641678080473
    margin_ratio: 1.008502418723062
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0665051784038735
    gauge_x_over_l: 1.1272640354949952
    margin_min_m: 0.010392371882363206
    margin_ratio: 0.993509644864171
    level_margin_min_m: 0.010460262702113992
- slope_deg: -5.0
  pp: 6
  method: torso
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 1.8503769352885566
  x_over_l: 1.5666001070386921
  d_hip_pair_deg: 11.176469269264496
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.176469466117728
  swing_clearance_m: 0.04000174207286844
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5658835519812027
    gauge_x_over_l: 1.6233997248820107
    margin_min_m: 0.010266988585063891
    margin_ratio: 0.9997448752605208
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.567790246507974
    gauge_x_over_l: 1.6286420684808833
    margin_min_m: 0.01063646065319906
    margin_ratio: 1.0005715767623033
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5666597588526738
    gauge_x_over_l: 1.6247901971017482
    margin_min_m: 0.010640732177626755
    margin_ratio: 1.0090928267257746
    level_margin_min_m: 0.010544849686577368
- slope_deg: 5.0
  pp: 0
  method: torso
  reference_x_over_l: 0.7500001870356297
  uncorrected_x_over_l: 0.4631739967183798
  x_over_l: 0.7500001870356297
  d_hip_pair_deg: -11.297084776301697
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.297084760478077
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7498019547250139
    gauge_x_over_l: 0.7505417922695037
    margin_min_m: 0.08483041730632558
    margin_ratio: 1.0000075328928604
    level_margin_min_m: 0.08482977829269434
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7503647231122497
    gauge_x_over_l: 0.7497293085822458
    margin_min_m: 0.08479270924615433
    margin_ratio: 1.0009177445694413
    level_margin_min_m: 0.08471496254932427
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7498455234412125
    gauge_x_over_l: 0.7497501764611321
    margin_min_m: 0.08486450829584274
    margin_ratio: 1.000120359101649
    level_margin_min_m: 0.08485429530908829
- slope_deg: 5.0
  pp: 1
  method: torso
  reference_x_over_l: 1.003299988203997
  uncorrected_x_over_l: 0.7225019271176469
  x_over_l: 1.003299988203997
  d_hip_pair_deg: -11.25360154571007
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 21.302679702839693
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.002995970417587
    gauge_x_over_l: 1.0051936920646936
    margin_min_m: 0.014753783521358166
    margin_ratio: 1.0083431530027063
    level_margin_min_m: 0.014631708935022213
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0039798466452061
    gauge_x_over_l: 1.002638064320267
    margin_min_m: 0.014727094688832763
    margin_ratio: 1.011233891248536
    level_margin_min_m: 0.014563490025685081
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0033547932278548
    gauge_x_over_l: 1.0021915322590558
    margin_min_m: 0.014751301725060987
    margin_ratio: 0.9964906970952102
    level_margin_min_m: 0.014803250816150436
- slope_deg: 5.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 0.782823278788827
  x_over_l: 1.0666001070386923
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -5.397689291611768
  d_right_ankle_deg: -5.397689291611759
  within_range: true
  feasible: true
  torso_tilt_deg: 5.39768909476008
  swing_clearance_m: 0.0398243385899482
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670027130283295
    gauge_x_over_l: 1.1267897451942845
    margin_min_m: 0.010306709921737005
    margin_ratio: 0.9932150091141728
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670345030034831
    gauge_x_over_l: 1.125039421931231
    margin_min_m: 0.01041431048321432
    margin_ratio: 1.0017373634820723
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0668340509634606
    gauge_x_over_l: 1.1276422259352048
    margin_min_m: 0.010226365323524013
    margin_ratio: 0.9776394355236692
    level_margin_min_m: 0.010460262702113992
- slope_deg: 5.0
  pp: 3
  method: torso
  reference_x_over_l: 1.047899994312928
  uncorrected_x_over_l: 0.7652940379497684
  x_over_l: 1.0478999943129277
  d_hip_pair_deg: -11.223179197830634
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 3.220035798258315
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0477824843015053
    gauge_x_over_l: 0.9030625773441591
    margin_min_m: 0.024587602036982705
    margin_ratio: 0.9993281321037867
    level_margin_min_m: 0.02460413276390094
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0486123840815622
    gauge_x_over_l: 0.9037953361896955
    margin_min_m: 0.024605847596622817
    margin_ratio: 1.0041238676605733
    level_margin_min_m: 0.02450479307294028
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0482864544272372
    gauge_x_over_l: 0.9031120174710634
    margin_min_m: 0.024690187674878083
    margin_ratio: 1.0036611385354417
    level_margin_min_m: 0.024600123215796115
- slope_deg: 5.0
  pp: 4
  method: torso
  reference_x_over_l: 1.2500001870356297
  uncorrected_x_over_l: 0.9631739967183799
  x_over_l: 1.2500001870356297
  d_hip_pair_deg: -11.297084776301698
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.297084760478077
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2496174988422557
    gauge_x_over_l: 1.250829302350162
    margin_min_m: 0.08483245416370401
    margin_ratio: 1.0005718375682449
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.25016264361975
    gauge_x_over_l: 1.2511317261705044
    margin_min_m: 0.08483184348139766
    margin_ratio: 1.0004397713701778
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2495996834428569
    gauge_x_over_l: 1.25021851925493
    margin_min_m: 0.08483347303740185
    margin_ratio: 0.9999927422621389
    level_margin_min_m: 0.08483408874097963
- slope_deg: 5.0
  pp: 5
  method: torso
  reference_x_over_l: 1.503299988203997
  uncorrected_x_over_l: 1.222501927117647
  x_over_l: 1.503299988203997
  d_hip_pair_deg: -11.253601545710074
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 21.302679702839693
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5027926244847025
    gauge_x_over_l: 1.504982153998844
    margin_min_m: 0.014849234751345473
    margin_ratio: 1.003181588812498
    level_margin_min_m: 0.014802140426962027
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5035859462486771
    gauge_x_over_l: 1.5046071017482905
    margin_min_m: 0.01481778102090116
    margin_ratio: 0.9912837516511758
    level_margin_min_m: 0.014948072129921695
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5028740596832248
    gauge_x_over_l: 1.5041574907614397
    margin_min_m: 0.01472666498997276
    margin_ratio: 0.99812506488399
    level_margin_min_m: 0.014754328398400064
- slope_deg: 5.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 1.282823278788827
  x_over_l: 1.5666001070386923
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -5.397689291611759
  d_right_ankle_deg: -5.397689291611768
  within_range: true
  feasible: true
  torso_tilt_deg: 5.39768909476008
  swing_clearance_m: 0.0398243385899482
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5664059142709033
    gauge_x_over_l: 1.6260996280621685
    margin_min_m: 0.010403433569334344
    margin_ratio: 1.0130311638980511
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.56748289371071
    gauge_x_over_l: 1.62918258028069
    margin_min_m: 0.010651244734709969
    margin_ratio: 1.0019623149251813
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5668702606038514
    gauge_x_over_l: 1.6234723320334024
    margin_min_m: 0.0107565147965022
    margin_ratio: 1.0200728427826014
    level_margin_min_m: 0.010544849686577368
- slope_deg: 5.0
  pp: 7
  method: torso
  reference_x_over_l: 1.547899994312928
  uncorrected_x_over_l: 1.2652940379497686
  x_over_l: 1.5478999943129277
  d_hip_pair_deg: -11.223179197830634
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 3.220035798258315
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.547851803630463
    gauge_x_over_l: 1.4047530370007715
    margin_min_m: 0.024587085083663213
    margin_ratio: 1.0086771551900147
    level_margin_min_m: 0.024375574441389523
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.548383907133478
    gauge_x_over_l: 1.403372605680193
    margin_min_m: 0.024509463700240434
    margin_ratio: 0.9970338895462211
    level_margin_min_m: 0.024582377747857095
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5478597590738397
    gauge_x_over_l: 1.4025411071525848
    margin_min_m: 0.024583026804102133
    margin_ratio: 0.998389573208625
    level_margin_min_m: 0.024622679827371582
- slope_deg: 5.0
  pp: 2
  method: torso
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 0.782823278788827
  x_over_l: 1.0666001070386921
  d_hip_pair_deg: -11.176469268472731
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.176469071620584
  swing_clearance_m: 0.040001742072868426
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670695319274779
    gauge_x_over_l: 1.1268908939627669
    margin_min_m: 0.010380804430577803
    margin_ratio: 1.0003551904943062
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670646670933284
    gauge_x_over_l: 1.1245173479899442
    margin_min_m: 0.01039344169861555
    margin_ratio: 0.9997300254737863
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.066286658865809
    gauge_x_over_l: 1.1261962554881437
    margin_min_m: 0.010462785250828733
    margin_ratio: 1.0002411553884045
    level_margin_min_m: 0.010460262702113992
- slope_deg: 5.0
  pp: 6
  method: torso
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 1.282823278788827
  x_over_l: 1.566600107038692
  d_hip_pair_deg: -11.176469268472728
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.17646907162055
  swing_clearance_m: 0.040001742072868426
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.566318424023669
    gauge_x_over_l: 1.627106306506327
    margin_min_m: 0.010370959718492728
    margin_ratio: 1.0098690325983135
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5676808442592336
    gauge_x_over_l: 1.6317680626160491
    margin_min_m: 0.010644644175773195
    margin_ratio: 1.001341400517822
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5666390956677738
    gauge_x_over_l: 1.625074011726581
    margin_min_m: 0.010638163172461189
    margin_ratio: 1.008849200193209
    level_margin_min_m: 0.010544849686577368
- slope_deg: 10.0
  pp: 0
  method: torso
  reference_x_over_l: 0.7500001870356297
  uncorrected_x_over_l: 0.1719230500844386
  x_over_l: 0.7500001870356298
  d_hip_pair_deg: -22.62286698407079
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.622866968247116
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7496746287505885
    gauge_x_over_l: 0.7506462875216413
    margin_min_m: 0.0848258756428947
    margin_ratio: 0.9999539943416312
    level_margin_min_m: 0.08482977829269434
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7505496120184016
    gauge_x_over_l: 0.7502887433127579
    margin_min_m: 0.08476948831004162
    margin_ratio: 1.000643637901458
    level_margin_min_m: 0.08471496254932427
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7499393001844159
    gauge_x_over_l: 0.750092414009442
    margin_min_m: 0.08486161586671546
    margin_ratio: 1.000086272092656
    level_margin_min_m: 0.08485429530908829
- slope_deg: 10.0
  pp: 1
  method: torso
  reference_x_over_l: 1.003299988203997
  uncorrected_x_over_l: 0.43737210332464826
  x_over_l: 1.003299988203997
  d_hip_pair_deg: -22.581944487180603
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 32.63102264431015
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0035318785378706
    gauge_x_over_l: 1.0041794800010218
    margin_min_m: 0.014832186983353757
    margin_ratio: 1.013701615390372
    level_margin_min_m: 0.014631708935022213
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0037069697275551
    gauge_x_over_l: 1.0052364364447857
    margin_min_m: 0.01459660748287584
    margin_ratio: 1.0022740055530885
    level_margin_min_m: 0.014563490025685081
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.00346472345471
    gauge_x_over_l: 1.0018281228509158
    margin_min_m: 0.014629486048465565
    margin_ratio: 0.9882617156296986
    level_margin_min_m: 0.014803250816150436
- slope_deg: 10.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 0.49466873554738355
  x_over_l: 1.066600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -10.782752402909962
  d_right_ankle_deg: -10.782752402909834
  within_range: true
  feasible: true
  torso_tilt_deg: 10.782752206057799
  swing_clearance_m: 0.03929540386966289
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0668884916269055
    gauge_x_over_l: 1.1264007367378555
    margin_min_m: 0.010422889102428987
    margin_ratio: 1.0044107162686453
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670909652222402
    gauge_x_over_l: 1.126564300555657
    margin_min_m: 0.010502588591149054
    margin_ratio: 1.0102287061627286
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.066476541088509
    gauge_x_over_l: 1.1257647746377977
    margin_min_m: 0.01045652176734181
    margin_ratio: 0.9996423670342978
    level_margin_min_m: 0.010460262702113992
- slope_deg: 10.0
  pp: 3
  method: torso
  reference_x_over_l: 1.047899994312928
  uncorrected_x_over_l: 0.4783284291811948
  x_over_l: 1.047899994312928
  d_hip_pair_deg: -22.438905855292806
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 14.435762455720125
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0478126752104489
    gauge_x_over_l: 0.903343595326839
    margin_min_m: 0.02455839376412912
    margin_ratio: 0.9981410033748912
    level_margin_min_m: 0.02460413276390094
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0484222809845685
    gauge_x_over_l: 0.9042958657688942
    margin_min_m: 0.02459763249978945
    margin_ratio: 1.003788623171509
    level_margin_min_m: 0.02450479307294028
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0481017098265655
    gauge_x_over_l: 0.9025963330273714
    margin_min_m: 0.024653364641013625
    margin_ratio: 1.0021642747375885
    level_margin_min_m: 0.024600123215796115
- slope_deg: 10.0
  pp: 4
  method: torso
  reference_x_over_l: 1.2500001870356297
  uncorrected_x_over_l: 0.6719230500844386
  x_over_l: 1.2500001870356297
  d_hip_pair_deg: -22.62286698407079
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.622866968247116
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.249587975012479
    gauge_x_over_l: 1.2508031885454627
    margin_min_m: 0.08484943510615843
    margin_ratio: 1.0007721223880437
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2501758451247198
    gauge_x_over_l: 1.250430061651722
    margin_min_m: 0.08483452157225087
    margin_ratio: 1.0004713546588455
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2494502755183
    gauge_x_over_l: 1.2493780586699903
    margin_min_m: 0.08480357598502625
    margin_ratio: 0.9996403243506683
    level_margin_min_m: 0.08483408874097963
- slope_deg: 10.0
  pp: 5
  method: torso
  reference_x_over_l: 1.503299988203997
  uncorrected_x_over_l: 0.9373721033246483
  x_over_l: 1.503299988203997
  d_hip_pair_deg: -22.581944487180603
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 32.63102264431015
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5027590672073332
    gauge_x_over_l: 1.505577552195586
    margin_min_m: 0.01472806815543822
    margin_ratio: 0.994995840507709
    level_margin_min_m: 0.014802140426962027
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5037317601527755
    gauge_x_over_l: 1.5048210963874675
    margin_min_m: 0.014949210941998513
    margin_ratio: 1.0000761845451989
    level_margin_min_m: 0.014948072129921695
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5028468189989574
    gauge_x_over_l: 1.504052374828685
    margin_min_m: 0.014513032092285692
    margin_ratio: 0.9836457275723551
    level_margin_min_m: 0.014754328398400064
- slope_deg: 10.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 0.9946687355473836
  x_over_l: 1.566600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -10.782752402909834
  d_right_ankle_deg: -10.782752402909962
  within_range: true
  feasible: true
  torso_tilt_deg: 10.782752206057799
  swing_clearance_m: 0.039295403869662904
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5664634739062695
    gauge_x_over_l: 1.6271945956620641
    margin_min_m: 0.010263707714731223
    margin_ratio: 0.9994254015147088
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5675494295654129
    gauge_x_over_l: 1.629780551649623
    margin_min_m: 0.010576399186439319
    margin_ratio: 0.9949215961477108
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5669313293067726
    gauge_x_over_l: 1.6248015116221355
    margin_min_m: 0.010707462850838389
    margin_ratio: 1.0154210983650163
    level_margin_min_m: 0.010544849686577368
- slope_deg: 10.0
  pp: 7
  method: torso
  reference_x_over_l: 1.547899994312928
  uncorrected_x_over_l: 0.9783284291811947
  x_over_l: 1.5478999943129281
  d_hip_pair_deg: -22.438905855292806
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 14.435762455720125
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.548061431514472
    gauge_x_over_l: 1.4056489712068574
    margin_min_m: 0.024579427066592694
    margin_ratio: 1.0083629875346458
    level_margin_min_m: 0.024375574441389523
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5480417258911023
    gauge_x_over_l: 1.4015973407027549
    margin_min_m: 0.02446540168035547
    margin_ratio: 0.9952414665212025
    level_margin_min_m: 0.024582377747857095
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5478791374910108
    gauge_x_over_l: 1.4029615176825674
    margin_min_m: 0.02456803383099304
    margin_ratio: 0.9977806641372239
    level_margin_min_m: 0.024622679827371582
- slope_deg: 10.0
  pp: 2
  method: torso
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: 0.49466873554738355
  x_over_l: 1.066600107038692
  d_hip_pair_deg: -22.378175446939327
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.378175250086816
  swing_clearance_m: 0.04000174207286861
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0669222435570491
    gauge_x_over_l: 1.1278660427223095
    margin_min_m: 0.010355360976359876
    margin_ratio: 0.9979033100392584
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0670928391564045
    gauge_x_over_l: 1.1256247065769824
    margin_min_m: 0.010474405618683945
    margin_ratio: 1.0075178270720977
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0664087513707823
    gauge_x_over_l: 1.1262747167669067
    margin_min_m: 0.010373884452034975
    margin_ratio: 0.991742248494241
    level_margin_min_m: 0.010460262702113992
- slope_deg: 10.0
  pp: 6
  method: torso
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 0.9946687355473836
  x_over_l: 1.566600107038692
  d_hip_pair_deg: -22.378175446939327
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.378175250086816
  swing_clearance_m: 0.04000174207286861
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5661119670421988
    gauge_x_over_l: 1.6242371266898177
    margin_min_m: 0.010169947715368196
    margin_ratio: 0.9902955502354369
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5678025071380157
    gauge_x_over_l: 1.6281946868496122
    margin_min_m: 0.01062745813837878
    margin_ratio: 0.9997247104275095
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5664421392863421
    gauge_x_over_l: 1.6243047235427843
    margin_min_m: 0.010610602709259025
    margin_ratio: 1.00623555808153
    level_margin_min_m: 0.010544849686577368
- slope_deg: 20.0
  pp: 0
  method: torso
  reference_x_over_l: 0.7500001870356297
  uncorrected_x_over_l: -0.4432537898355329
  x_over_l: 0.75000018703563
  d_hip_pair_deg: -45.49456182883548
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 45.49456181301179
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7499526012270774
    gauge_x_over_l: 0.7506612697776742
    margin_min_m: 0.08482304980585312
    margin_ratio: 0.9999206824893729
    level_margin_min_m: 0.08482977829269434
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7504367354707426
    gauge_x_over_l: 0.7500857514457996
    margin_min_m: 0.08481644789879024
    margin_ratio: 1.001197962513492
    level_margin_min_m: 0.08471496254932427
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.7498922433040855
    gauge_x_over_l: 0.7499430325694646
    margin_min_m: 0.08488942897000362
    margin_ratio: 1.0004140469352476
    level_margin_min_m: 0.08485429530908829
- slope_deg: 20.0
  pp: 1
  method: torso
  reference_x_over_l: 1.003299988203997
  uncorrected_x_over_l: -0.16487577258826114
  x_over_l: 1.0032999882039966
  d_hip_pair_deg: -45.641438468843795
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 55.69051662597326
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0032625350720068
    gauge_x_over_l: 1.0025153911236768
    margin_min_m: 0.014497386476297641
    margin_ratio: 0.9908197696303909
    level_margin_min_m: 0.014631708935022213
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0038545383466266
    gauge_x_over_l: 1.0051580575808066
    margin_min_m: 0.01478429273023934
    margin_ratio: 1.0151613867393625
    level_margin_min_m: 0.014563490025685081
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0034329007676355
    gauge_x_over_l: 1.0049272457429845
    margin_min_m: 0.014717416874851848
    margin_ratio: 0.9942016829705443
    level_margin_min_m: 0.014803250816150436
- slope_deg: 20.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: -0.11396791737532996
  x_over_l: 1.066600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -21.50342290275717
  d_right_ankle_deg: -21.503422902756682
  within_range: true
  feasible: true
  torso_tilt_deg: 21.503422705904665
  swing_clearance_m: 0.03721734578436764
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0669550847026272
    gauge_x_over_l: 1.1286647943308703
    margin_min_m: 0.010264713460725567
    margin_ratio: 0.9891679838536415
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.067100714573237
    gauge_x_over_l: 1.1222465664698729
    margin_min_m: 0.010336509586869895
    margin_ratio: 0.9942538085308132
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.067028096711012
    gauge_x_over_l: 1.1266316047910705
    margin_min_m: 0.010341195879487213
    margin_ratio: 0.9886172244409583
    level_margin_min_m: 0.010460262702113992
- slope_deg: 20.0
  pp: 3
  method: torso
  reference_x_over_l: 1.047899994312928
  uncorrected_x_over_l: -0.12779697026631165
  x_over_l: 1.0478999943129281
  d_hip_pair_deg: -44.95452608291576
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 36.95138268334296
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0481890421463165
    gauge_x_over_l: 0.9045994279275169
    margin_min_m: 0.0243959314642328
    margin_ratio: 0.9915379541451016
    level_margin_min_m: 0.02460413276390094
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0482397298501531
    gauge_x_over_l: 0.900412046379675
    margin_min_m: 0.02451938833607001
    margin_ratio: 1.0005956085034584
    level_margin_min_m: 0.02450479307294028
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.048574394625267
    gauge_x_over_l: 0.9060204765595886
    margin_min_m: 0.024189529231172433
    margin_ratio: 0.9833092712169819
    level_margin_min_m: 0.024600123215796115
- slope_deg: 20.0
  pp: 4
  method: torso
  reference_x_over_l: 1.2500001870356297
  uncorrected_x_over_l: 0.056746210164467126
  x_over_l: 1.25000018703563
  d_hip_pair_deg: -45.49456182883548
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 45.49456181301179
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.249694915565532
    gauge_x_over_l: 1.2509039549834884
    margin_min_m: 0.08484527491722708
    margin_ratio: 1.0007230542816838
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2503094554551712
    gauge_x_over_l: 1.2512241228408045
    margin_min_m: 0.08477451291738727
    margin_ratio: 0.9997636599714711
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2496139827547799
    gauge_x_over_l: 1.250092915852358
    margin_min_m: 0.08479509303428104
    margin_ratio: 0.9995403297509607
    level_margin_min_m: 0.08483408874097963
- slope_deg: 20.0
  pp: 5
  method: torso
  reference_x_over_l: 1.503299988203997
  uncorrected_x_over_l: 0.3351242274117391
  x_over_l: 1.5032999882039966
  d_hip_pair_deg: -45.641438468843795
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 55.69051662597326
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5025240154086172
    gauge_x_over_l: 1.5018181991784272
    margin_min_m: 0.01437117719755286
    margin_ratio: 0.9708850735786718
    level_margin_min_m: 0.014802140426962027
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5035888335006564
    gauge_x_over_l: 1.502836216726823
    margin_min_m: 0.01443182033125303
    margin_ratio: 0.9654636534944677
    level_margin_min_m: 0.014948072129921695
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.502831476588645
    gauge_x_over_l: 1.5031213587249384
    margin_min_m: 0.01471540877208111
    margin_ratio: 0.9973621553439753
    level_margin_min_m: 0.014754328398400064
- slope_deg: 20.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 0.38603208262467004
  x_over_l: 1.566600107038692
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -21.503422902756682
  d_right_ankle_deg: -21.50342290275717
  within_range: true
  feasible: true
  torso_tilt_deg: 21.503422705904665
  swing_clearance_m: 0.03721734578436764
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5666096100177358
    gauge_x_over_l: 1.626955602136423
    margin_min_m: 0.010151760421038799
    margin_ratio: 0.9885245680092444
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.567860911241712
    gauge_x_over_l: 1.628841297019997
    margin_min_m: 0.01069364861428758
    margin_ratio: 1.005951246773206
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5669461089405687
    gauge_x_over_l: 1.6228391496421308
    margin_min_m: 0.010422589856436262
    margin_ratio: 0.9884057304015692
    level_margin_min_m: 0.010544849686577368
- slope_deg: 20.0
  pp: 7
  method: torso
  reference_x_over_l: 1.547899994312928
  uncorrected_x_over_l: 0.3722030297336887
  x_over_l: 1.5478999943129281
  d_hip_pair_deg: -44.95452608291576
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 36.95138268334296
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5476269177924762
    gauge_x_over_l: 1.4055067010223083
    margin_min_m: 0.024594290613334454
    margin_ratio: 1.0089727596972464
    level_margin_min_m: 0.024375574441389523
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5487066968837653
    gauge_x_over_l: 1.406669461982307
    margin_min_m: 0.02423317585653386
    margin_ratio: 0.9857946251210921
    level_margin_min_m: 0.024582377747857095
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5479075947810133
    gauge_x_over_l: 1.3987796855596855
    margin_min_m: 0.02410296920479038
    margin_ratio: 0.978893011393363
    level_margin_min_m: 0.024622679827371582
- slope_deg: 20.0
  pp: 2
  method: torso
  reference_x_over_l: 1.066600107038692
  uncorrected_x_over_l: -0.11396791737532996
  x_over_l: 1.0666001070386923
  d_hip_pair_deg: -44.97439852667818
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 44.97439832982555
  swing_clearance_m: 0.04000174207286855
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0672665484677952
    gauge_x_over_l: 1.1254854255601232
    margin_min_m: 0.010319168305169796
    margin_ratio: 0.9944155720007493
    level_margin_min_m: 0.01037711857670107
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0672117574222661
    gauge_x_over_l: 1.124782823283557
    margin_min_m: 0.010346782188338463
    margin_ratio: 0.9952419151104867
    level_margin_min_m: 0.010396248420857372
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.066649352317698
    gauge_x_over_l: 1.1253215445827967
    margin_min_m: 0.010245804151306189
    margin_ratio: 0.9794977853888448
    level_margin_min_m: 0.010460262702113992
- slope_deg: 20.0
  pp: 6
  method: torso
  reference_x_over_l: 1.566600107038692
  uncorrected_x_over_l: 0.38603208262467004
  x_over_l: 1.5666001070386923
  d_hip_pair_deg: -44.97439852667818
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 44.97439832982555
  swing_clearance_m: 0.04000174207286855
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5664510759335568
    gauge_x_over_l: 1.6246286900794098
    margin_min_m: 0.01021695256177139
    margin_ratio: 0.9948726327864358
    level_margin_min_m: 0.010269608616286674
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.567897927626314
    gauge_x_over_l: 1.6294626355405857
    margin_min_m: 0.010476562585986227
    margin_ratio: 0.9855299697419952
    level_margin_min_m: 0.010630384572403126
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.567118390486476
    gauge_x_over_l: 1.6264035686052836
    margin_min_m: 0.010545646145166681
    margin_ratio: 1.0000755305777689
    level_margin_min_m: 0.010544849686577368
