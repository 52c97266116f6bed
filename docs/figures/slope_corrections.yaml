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
  true_x_over_l: 1.0069863907034229
  gauge_x_over_l: 1.0099056816486731
  margin_min_m: -0.008124437421142537
- pp: 1
  seed: 1
  fell: false
  true_x_over_l: 1.0077454040686664
  gauge_x_over_l: 1.0079298613981647
  margin_min_m: -0.008103372466805649
- pp: 1
  seed: 2
  fell: false
  true_x_over_l: 1.0068059092505866
  gauge_x_over_l: 1.0037301619267989
  margin_min_m: 0.007320070775758697
- pp: 2
  seed: 0
  fell: false
  true_x_over_l: 1.0707415539930338
  gauge_x_over_l: 1.120088528571362
  margin_min_m: 0.008511431757488096
- pp: 2
  seed: 1
  fell: false
  true_x_over_l: 1.0708884995596657
  gauge_x_over_l: 1.1171975078431882
  margin_min_m: 0.008280656526938693
- pp: 2
  seed: 2
  fell: false
  true_x_over_l: 1.0700496609142165
  gauge_x_over_l: 1.1195108373880889
  margin_min_m: 0.008330912220572442
- pp: 3
  seed: 0
  fell: false
  true_x_over_l: 1.1183745773708587
  gauge_x_over_l: 1.0739332893613596
  margin_min_m: 0.007862403301938665
- pp: 3
  seed: 1
  fell: false
  true_x_over_l: 1.119145141177706
  gauge_x_over_l: 1.0822817348486178
  margin_min_m: 0.0073197932472116155
- pp: 3
  seed: 2
  fell: false
  true_x_over_l: 1.1186687498187475
  gauge_x_over_l: 1.120813254314402
  margin_min_m: -0.10159030133816462
- pp: 4
  seed: 0
  fell: false
  true_x_over_l: 1.2497165232798628
  gauge_x_over_l: 1.2508527924625321
  margin_min_m: 0.08478397150361323
- pp: 4
  seed: 1
  fell: false
  true_x_over_l: 1.250504235366597
  gauge_x_over_l: 1.2504290930937179
  margin_min_m: 0.08479455326452491
- pp: 4
  seed: 2
  fell: false
  true_x_over_l: 1.2499102338861805
  gauge_x_over_l: 1.2496850770260555
  margin_min_m: 0.08483408874097963
- pp: 5
  seed: 0
  fell: false
  true_x_over_l: 1.5068953136406702
  gauge_x_over_l: 1.5099002246972921
  margin_min_m: 0.0072556505008131355
- pp: 5
  seed: 1
  fell: false
  true_x_over_l: 1.5080109760926181
  gauge_x_over_l: 1.5138386247984086
  margin_min_m: 0.007450442185740788
- pp: 5
  seed: 2
  fell: false
  true_x_over_l: 1.5068488081299511
  gauge_x_over_l: 1.5051475777942027
  margin_min_m: 0.007304286134990617
- pp: 6
  seed: 0
  fell: false
  true_x_over_l: 1.0693991552822775
  gauge_x_over_l: 1.61628921916761
  margin_min_m: 0.008238464746381296
- pp: 6
  seed: 1
  fell: false
  true_x_over_l: 1.0715066796988184
  gauge_x_over_l: 1.620045596807026
  margin_min_m: 0.008595282215434952
- pp: 6
  seed: 2
  fell: false
  true_x_over_l: 1.0715217554448815
  gauge_x_over_l: 1.6162855614721612
  margin_min_m: 0.008655231100127768
- pp: 7
  seed: 0
  fell: false
  true_x_over_l: 0.6181408969369181
  gauge_x_over_l: 1.5812680008261462
  margin_min_m: 0.007585855387300649
- pp: 7
  seed: 1
  fell: true
  true_x_over_l: 0.621274454792656
  gauge_x_over_l: 1.7661440904049128
  margin_min_m: -0.5443723990766848
- pp: 7
  seed: 2
  fell: false
  true_x_over_l: 0.6189834617783796
  gauge_x_over_l: 1.5719838133502837
  margin_min_m: 0.00761353411532837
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
  reference_x_over_l: 1.007168968225916
  uncorrected_x_over_l: 1.5712103097047603
  x_over_l: 1.0071689682259162
  d_hip_pair_deg: 22.341352533838535
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 12.137146202064526
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.007142959116933
    gauge_x_over_l: 1.0101750508161027
    margin_min_m: 0.007669444021509951
    margin_ratio: -0.943996934674081
    level_margin_min_m: -0.008124437421142537
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0081431897431752
    gauge_x_over_l: 1.003028154098244
    margin_min_m: 0.0072956414425003864
    margin_ratio: -0.900321621940245
    level_margin_min_m: -0.008103372466805649
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0067588222374844
    gauge_x_over_l: 1.0122714716912844
    margin_min_m: 0.007160821347396382
    margin_ratio: 0.9782448239585757
    level_margin_min_m: 0.007320070775758697
- slope_deg: -10.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 1.6416045014039493
  x_over_l: 1.0702418208292512
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 10.823066680877902
  d_right_ankle_deg: 10.823066680877428
  within_range: true
  feasible: true
  torso_tilt_deg: 10.823066805502934
  swing_clearance_m: 0.039289313747571955
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0703199868347564
    gauge_x_over_l: 1.1178246314988673
    margin_min_m: 0.008284428642729923
    margin_ratio: 0.9733296205355271
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0706587850673532
    gauge_x_over_l: 1.1168075469475949
    margin_min_m: 0.008365306107515359
    margin_ratio: 1.0102225687421382
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0697249242232436
    gauge_x_over_l: 1.1192709671515009
    margin_min_m: 0.0082888776113227
    margin_ratio: 0.9949543809685163
    level_margin_min_m: 0.008330912220572442
- slope_deg: -10.0
  pp: 3
  method: torso
  reference_x_over_l: 1.118520564700881
  uncorrected_x_over_l: 1.6855568323444066
  x_over_l: 1.1185205647008811
  d_hip_pair_deg: 22.318346052645488
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 27.516332426324578
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.1115435172253154
    gauge_x_over_l: 1.1541694352209635
    margin_min_m: -0.25646587087429057
    margin_ratio: -32.61927187213262
    level_margin_min_m: 0.007862403301938665
  - seed: 1
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.0493574481577512
    gauge_x_over_l: 1.3762649419478221
    margin_min_m: -0.47022324339462157
    margin_ratio: -64.23996245710181
    level_margin_min_m: 0.0073197932472116155
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.0598392909871237
    gauge_x_over_l: 1.3471103541786846
    margin_min_m: -0.47132169569426985
    margin_ratio: 4.6394359450256655
    level_margin_min_m: -0.10159030133816462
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
    true_x_over_l: 1.249584363828614
    gauge_x_over_l: 1.251184309141442
    margin_min_m: 0.08484172208024794
    margin_ratio: 1.0006811496985872
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2503088617507279
    gauge_x_over_l: 1.250343418083907
    margin_min_m: 0.08481354202814126
    margin_ratio: 1.0002239384829013
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2498664659424028
    gauge_x_over_l: 1.2499376409407559
    margin_min_m: 0.08483955306390696
    margin_ratio: 1.0000644118774473
    level_margin_min_m: 0.08483408874097963
- slope_deg: -10.0
  pp: 5
  method: torso
  reference_x_over_l: 1.507168968225916
  uncorrected_x_over_l: 2.0712103097047603
  x_over_l: 1.507168968225916
  d_hip_pair_deg: 22.341352533838535
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 12.137146202064526
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5065018013695308
    gauge_x_over_l: 1.5134172396970849
    margin_min_m: 0.007439124468783827
    margin_ratio: 1.025287045999546
    level_margin_min_m: 0.0072556505008131355
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5084908362092775
    gauge_x_over_l: 1.5090090939777392
    margin_min_m: 0.007406534430936085
    margin_ratio: 0.9941066914271562
    level_margin_min_m: 0.007450442185740788
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5073056591272962
    gauge_x_over_l: 1.5083859325806241
    margin_min_m: 0.007306410472437887
    margin_ratio: 1.0002908343687542
    level_margin_min_m: 0.007304286134990617
- slope_deg: -10.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 2.1416045014039495
  x_over_l: 1.5702418208292512
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 10.823066680877428
  d_right_ankle_deg: 10.823066680877902
  within_range: true
  feasible: true
  torso_tilt_deg: 10.823066805502934
  swing_clearance_m: 0.039289313747571955
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.1073015935113886
    gauge_x_over_l: 1.6176724730496068
    margin_min_m: 0.008218698196281694
    margin_ratio: 0.9976006998017095
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.109722953046162
    gauge_x_over_l: 1.619901828595852
    margin_min_m: 0.008478993323126566
    margin_ratio: 0.9864706138328349
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.1087077702609323
    gauge_x_over_l: 1.6167890110454597
    margin_min_m: 0.008730453870010679
    margin_ratio: 1.008691018069038
    level_margin_min_m: 0.008655231100127768
- slope_deg: -10.0
  pp: 7
  method: torso
  reference_x_over_l: 1.618520564700881
  uncorrected_x_over_l: 2.185556832344407
  x_over_l: 1.6185205647008813
  d_hip_pair_deg: 22.318346052645488
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 27.516332426324578
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.6187263565282073
    gauge_x_over_l: 1.5715311561129504
    margin_min_m: 0.007871204605628063
    margin_ratio: 1.037615958090252
    level_margin_min_m: 0.007585855387300649
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 0.5833530230727335
    gauge_x_over_l: 1.7399514462043386
    margin_min_m: -0.5390681850635392
    margin_ratio: 0.990256276728684
    level_margin_min_m: -0.5443723990766848
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.6186205515097961
    gauge_x_over_l: 1.5686437105277131
    margin_min_m: 0.00743346496544764
    margin_ratio: 0.9763488089561199
    level_margin_min_m: 0.00761353411532837
- slope_deg: -10.0
  pp: 2
  method: torso
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 1.6416045014039493
  x_over_l: 1.0702418208292512
  d_hip_pair_deg: 22.355544876487937
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.355545001112812
  swing_clearance_m: 0.04000083579819999
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0703848352876464
    gauge_x_over_l: 1.1193921157744071
    margin_min_m: 0.008480679086383922
    margin_ratio: 0.9963868980001962
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0706148063252714
    gauge_x_over_l: 1.1157900735153907
    margin_min_m: 0.008391275469637867
    margin_ratio: 1.0133587164664188
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0700502084346306
    gauge_x_over_l: 1.1198827163034877
    margin_min_m: 0.00829810240570852
    margin_ratio: 0.9960616780017318
    level_margin_min_m: 0.008330912220572442
- slope_deg: -10.0
  pp: 6
  method: torso
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 2.1416045014039495
  x_over_l: 1.5702418208292512
  d_hip_pair_deg: 22.355544876487937
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.355545001112812
  swing_clearance_m: 0.04000083579819999
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0699225416595124
    gauge_x_over_l: 1.6168236207231426
    margin_min_m: 0.008174385499355603
    margin_ratio: 0.9922219431655832
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.071567771812718
    gauge_x_over_l: 1.6202248870962666
    margin_min_m: 0.008437068037319997
    margin_ratio: 0.9815929047878332
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0709512517907123
    gauge_x_over_l: 1.6158709208191409
    margin_min_m: 0.00869552176508291
    margin_ratio: 1.004655065184169
    level_margin_min_m: 0.008655231100127768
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
  reference_x_over_l: 1.007168968225916
  uncorrected_x_over_l: 1.2870309776647493
  x_over_l: 1.0071689682259162
  d_hip_pair_deg: 11.178741234053934
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 0.9745349022840654
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0073754680145144
    gauge_x_over_l: 1.0075429304856827
    margin_min_m: -0.008265554359379729
    margin_ratio: 1.0173694412206262
    level_margin_min_m: -0.008124437421142537
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0077172199532862
    gauge_x_over_l: 1.0086612339231147
    margin_min_m: -0.007972295168839138
    margin_ratio: 0.983824352329422
    level_margin_min_m: -0.008103372466805649
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0067886566930349
    gauge_x_over_l: 1.0059679810621405
    margin_min_m: 0.007164056662450553
    margin_ratio: 0.9786868026160616
    level_margin_min_m: 0.007320070775758697
- slope_deg: -5.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 1.3537364800766543
  x_over_l: 1.070241820829251
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 5.40800296589211
  d_right_ankle_deg: 5.408002965892198
  within_range: true
  feasible: true
  torso_tilt_deg: 5.408003090517367
  swing_clearance_m: 0.03982279626947466
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0703352609596877
    gauge_x_over_l: 1.1181738428007826
    margin_min_m: 0.008339127514286683
    margin_ratio: 0.9797561387894785
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0705466358193207
    gauge_x_over_l: 1.1163468302240422
    margin_min_m: 0.008313176885537931
    margin_ratio: 1.0039272681451576
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0702582864773826
    gauge_x_over_l: 1.1200333768072344
    margin_min_m: 0.00832340091588384
    margin_ratio: 0.9990983814869572
    level_margin_min_m: 0.008330912220572442
- slope_deg: -5.0
  pp: 3
  method: torso
  reference_x_over_l: 1.118520564700881
  uncorrected_x_over_l: 1.39986857524093
  x_over_l: 1.1185205647008811
  d_hip_pair_deg: 11.136450329202205
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 16.334436702884958
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.1183807148638698
    gauge_x_over_l: 1.077205000921275
    margin_min_m: 0.007694039495783667
    margin_ratio: 0.9785862159839239
    level_margin_min_m: 0.007862403301938665
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.118923769647078
    gauge_x_over_l: 1.0734495088186828
    margin_min_m: 0.007486071897197632
    margin_ratio: 1.0227163041865093
    level_margin_min_m: 0.0073197932472116155
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.118378682646634
    gauge_x_over_l: 1.0757374562701019
    margin_min_m: 0.007855737694797728
    margin_ratio: -0.07732763454109913
    level_margin_min_m: -0.10159030133816462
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
    true_x_over_l: 1.2497524963047595
    gauge_x_over_l: 1.2509242749854947
    margin_min_m: 0.08482726956605906
    margin_ratio: 1.0005106868866598
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2503740342232534
    gauge_x_over_l: 1.2508082046006586
    margin_min_m: 0.08479680336720366
    margin_ratio: 1.0000265359341152
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2498293349374368
    gauge_x_over_l: 1.2493072292088778
    margin_min_m: 0.08484999388607038
    margin_ratio: 1.0001874853060462
    level_margin_min_m: 0.08483408874097963
- slope_deg: -5.0
  pp: 5
  method: torso
  reference_x_over_l: 1.507168968225916
  uncorrected_x_over_l: 1.7870309776647493
  x_over_l: 1.507168968225916
  d_hip_pair_deg: 11.178741234053938
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 0.9745349022840654
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.506921395391982
    gauge_x_over_l: 1.51168832180346
    margin_min_m: 0.007555225816440711
    margin_ratio: 1.0412885537408398
    level_margin_min_m: 0.0072556505008131355
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5079003784499052
    gauge_x_over_l: 1.5070508801617228
    margin_min_m: 0.007408114624075484
    margin_ratio: 0.9943187853002452
    level_margin_min_m: 0.007450442185740788
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5076836303756034
    gauge_x_over_l: 1.5052423365246785
    margin_min_m: 0.00712926853716608
    margin_ratio: 0.9760390550712233
    level_margin_min_m: 0.007304286134990617
- slope_deg: -5.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 1.8537364800766545
  x_over_l: 1.570241820829251
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: 5.408002965892198
  d_right_ankle_deg: 5.40800296589211
  within_range: true
  feasible: true
  torso_tilt_deg: 5.408003090517367
  swing_clearance_m: 0.03982279626947466
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0884484608609888
    gauge_x_over_l: 1.6171315739817738
    margin_min_m: 0.008362020730091463
    margin_ratio: 1.0149974525004113
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0904593639616984
    gauge_x_over_l: 1.6206060783865022
    margin_min_m: 0.008677885899416957
    margin_ratio: 1.00961035157562
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0906883903271185
    gauge_x_over_l: 1.6177608965620844
    margin_min_m: 0.008756629234318506
    margin_ratio: 1.0117152428418972
    level_margin_min_m: 0.008655231100127768
- slope_deg: -5.0
  pp: 7
  method: torso
  reference_x_over_l: 1.618520564700881
  uncorrected_x_over_l: 1.89986857524093
  x_over_l: 1.6185205647008811
  d_hip_pair_deg: 11.136450329202205
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 16.334436702884958
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.618105435352816
    gauge_x_over_l: 1.5683698474815608
    margin_min_m: 0.007896588222183754
    margin_ratio: 1.0409621353187535
    level_margin_min_m: 0.007585855387300649
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 0.58305521643369
    gauge_x_over_l: 1.7769452517467894
    margin_min_m: -0.5349029286458439
    margin_ratio: 0.9826047932501681
    level_margin_min_m: -0.5443723990766848
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.6191177899718332
    gauge_x_over_l: 1.5709199566567156
    margin_min_m: 0.007544286057453018
    margin_ratio: 0.9909046105492672
    level_margin_min_m: 0.00761353411532837
- slope_deg: -5.0
  pp: 2
  method: torso
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 1.3537364800766543
  x_over_l: 1.0702418208292512
  d_hip_pair_deg: 11.165309657249137
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.165309781874146
  swing_clearance_m: 0.04000083579819977
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0703021039991287
    gauge_x_over_l: 1.116913530009299
    margin_min_m: 0.008383567420129835
    margin_ratio: 0.9849773409455148
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0706431703728738
    gauge_x_over_l: 1.1163569841286027
    margin_min_m: 0.00845047612679837
    margin_ratio: 1.0205079874170868
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0701756885126665
    gauge_x_over_l: 1.1196489515499812
    margin_min_m: 0.008416304320931592
    margin_ratio: 1.010250030020516
    level_margin_min_m: 0.008330912220572442
- slope_deg: -5.0
  pp: 6
  method: torso
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 1.8537364800766545
  x_over_l: 1.570241820829251
  d_hip_pair_deg: 11.165309657249137
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.165309781874146
  swing_clearance_m: 0.04000083579819977
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0700447188024578
    gauge_x_over_l: 1.6153303544697308
    margin_min_m: 0.008419530952764966
    margin_ratio: 1.0219781490796815
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.071326734174443
    gauge_x_over_l: 1.620502029991069
    margin_min_m: 0.008581375552242138
    margin_ratio: 0.9983820585707074
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0711137755465865
    gauge_x_over_l: 1.6168546953293932
    margin_min_m: 0.008707238608976419
    margin_ratio: 1.0060087949411174
    level_margin_min_m: 0.008655231100127768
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
  reference_x_over_l: 1.007168968225916
  uncorrected_x_over_l: 0.727306958787083
  x_over_l: 1.0071689682259162
  d_hip_pair_deg: -11.221144453907597
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 21.425350785682152
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0070134150113201
    gauge_x_over_l: 1.007144301242131
    margin_min_m: 0.007800426973597919
    margin_ratio: -0.9601190296941136
    level_margin_min_m: -0.008124437421142537
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0075684043804043
    gauge_x_over_l: 1.0060880931876595
    margin_min_m: 0.007453861689910399
    margin_ratio: -0.9198468564099846
    level_margin_min_m: -0.008103372466805649
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.036189651300972
    gauge_x_over_l: 0.8325552577808916
    margin_min_m: -0.45764714961987196
    margin_ratio: -62.5194979173461
    level_margin_min_m: 0.007320070775758697
- slope_deg: 5.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 0.7867471615818473
  x_over_l: 1.0702418208292512
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -5.397853959333954
  d_right_ankle_deg: -5.397853959334102
  within_range: true
  feasible: true
  torso_tilt_deg: 5.397853834709973
  swing_clearance_m: 0.039823439864485125
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0708121144320628
    gauge_x_over_l: 1.1200608061724222
    margin_min_m: 0.008502684925329655
    margin_ratio: 0.9989723430313888
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0706080207322
    gauge_x_over_l: 1.1164958063733468
    margin_min_m: 0.00843811753643524
    margin_ratio: 1.0190155223784845
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0707050763864696
    gauge_x_over_l: 1.119717067508517
    margin_min_m: 0.00830042662824467
    margin_ratio: 0.9963406657613688
    level_margin_min_m: 0.008330912220572442
- slope_deg: 5.0
  pp: 3
  method: torso
  reference_x_over_l: 1.118520564700881
  uncorrected_x_over_l: 0.8371725541608315
  x_over_l: 1.1185205647008811
  d_hip_pair_deg: -11.116467486395075
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 5.918481112744761
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.1595881070275789
    gauge_x_over_l: 0.9964635937692777
    margin_min_m: -0.4879675370416517
    margin_ratio: -62.06340711641331
    level_margin_min_m: 0.007862403301938665
  - seed: 1
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.1506435953952283
    gauge_x_over_l: 1.0549724211297713
    margin_min_m: -0.46206045744956065
    margin_ratio: -63.12479626737775
    level_margin_min_m: 0.0073197932472116155
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.1662914176392079
    gauge_x_over_l: 0.9211391028469261
    margin_min_m: -0.4807322244907893
    margin_ratio: 4.732068102550176
    level_margin_min_m: -0.10159030133816462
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
    true_x_over_l: 1.2497857962875203
    gauge_x_over_l: 1.250829302350162
    margin_min_m: 0.08483245416370401
    margin_ratio: 1.0005718375682449
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2505639026714581
    gauge_x_over_l: 1.2511317261705044
    margin_min_m: 0.08483184348139766
    margin_ratio: 1.0004397713701778
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2500328776150225
    gauge_x_over_l: 1.25021851925493
    margin_min_m: 0.08483347303740185
    margin_ratio: 0.9999927422621389
    level_margin_min_m: 0.08483408874097963
- slope_deg: 5.0
  pp: 5
  method: torso
  reference_x_over_l: 1.507168968225916
  uncorrected_x_over_l: 1.2273069587870828
  x_over_l: 1.5071689682259162
  d_hip_pair_deg: -11.221144453907593
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 21.425350785682152
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5068642250189284
    gauge_x_over_l: 1.5155544495783275
    margin_min_m: 0.0072171294268275525
    margin_ratio: 0.9946908862298058
    level_margin_min_m: 0.0072556505008131355
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 1.534124452324817
    gauge_x_over_l: 1.3879039175464325
    margin_min_m: -0.5163727228450198
    margin_ratio: -69.30766120610834
    level_margin_min_m: 0.007450442185740788
  - seed: 2
    fell: true
    fall_reason: ground contact with 15
    true_x_over_l: 1.5454760677714032
    gauge_x_over_l: 1.2926568831451175
    margin_min_m: -0.5898163056494468
    margin_ratio: -80.74934288567604
    level_margin_min_m: 0.007304286134990617
- slope_deg: 5.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 1.286747161581847
  x_over_l: 1.5702418208292512
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -5.397853959334102
  d_right_ankle_deg: -5.397853959333954
  within_range: true
  feasible: true
  torso_tilt_deg: 5.397853834709973
  swing_clearance_m: 0.039823439864485125
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0513040173305832
    gauge_x_over_l: 1.6183637702491516
    margin_min_m: 0.008135645048189111
    margin_ratio: 0.9875195559661346
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0525430047798874
    gauge_x_over_l: 1.620885423607993
    margin_min_m: 0.008697454849722543
    margin_ratio: 1.0118870598692054
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0521795969198788
    gauge_x_over_l: 1.6154331373074513
    margin_min_m: 0.008550579315608733
    margin_ratio: 0.9879088399479604
    level_margin_min_m: 0.008655231100127768
- slope_deg: 5.0
  pp: 7
  method: torso
  reference_x_over_l: 1.618520564700881
  uncorrected_x_over_l: 1.3371725541608315
  x_over_l: 1.6185205647008813
  d_hip_pair_deg: -11.116467486395079
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 5.9184811127446375
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 15
    true_x_over_l: 0.6527071588792307
    gauge_x_over_l: 1.4505422236741692
    margin_min_m: -0.6109470824731049
    margin_ratio: -80.53766533644723
    level_margin_min_m: 0.007585855387300649
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 0.7048326053401518
    gauge_x_over_l: 1.3281136488033038
    margin_min_m: -0.5360760373089082
    margin_ratio: 0.9847597677952664
    level_margin_min_m: -0.5443723990766848
  - seed: 2
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 0.672511054467252
    gauge_x_over_l: 1.46193656436262
    margin_min_m: -0.5433693426735888
    margin_ratio: -71.36887212203074
    level_margin_min_m: 0.00761353411532837
- slope_deg: 5.0
  pp: 2
  method: torso
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 0.7867471615818473
  x_over_l: 1.070241820829251
  d_hip_pair_deg: -11.165309656753147
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.165309532128667
  swing_clearance_m: 0.040000835798199824
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.070832967883206
    gauge_x_over_l: 1.1193761636992468
    margin_min_m: 0.008384745080070904
    margin_ratio: 0.9851157030888795
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0708584867922686
    gauge_x_over_l: 1.1171739525926756
    margin_min_m: 0.008433152497674701
    margin_ratio: 1.0184159275583895
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0699719241924448
    gauge_x_over_l: 1.1188517759306742
    margin_min_m: 0.008316017888289328
    margin_ratio: 0.9982121606987607
    level_margin_min_m: 0.008330912220572442
- slope_deg: 5.0
  pp: 6
  method: torso
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 1.286747161581847
  x_over_l: 1.570241820829251
  d_hip_pair_deg: -11.165309656753147
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 11.165309532128667
  swing_clearance_m: 0.040000835798199824
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0696651059148254
    gauge_x_over_l: 1.615932809490076
    margin_min_m: 0.00822767296632653
    margin_ratio: 0.9986900738927714
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0714850730099208
    gauge_x_over_l: 1.6206651125647904
    margin_min_m: 0.008589606701037436
    margin_ratio: 0.9993396942351324
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0706104955920064
    gauge_x_over_l: 1.616547149167146
    margin_min_m: 0.008768593659652409
    margin_ratio: 1.0130975774318687
    level_margin_min_m: 0.008655231100127768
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
  reference_x_over_l: 1.007168968225916
  uncorrected_x_over_l: 0.44312762674707246
  x_over_l: 1.007168968225916
  d_hip_pair_deg: -22.515464823647715
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 32.71967115542219
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 6
    true_x_over_l: 1.1107860377886722
    gauge_x_over_l: 0.6612067083045691
    margin_min_m: -0.5675662237234429
    margin_ratio: 69.85914153839666
    level_margin_min_m: -0.008124437421142537
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0076088530525018
    gauge_x_over_l: 1.0076246467551622
    margin_min_m: -0.00803289381640958
    margin_ratio: 0.9913025532659673
    level_margin_min_m: -0.008103372466805649
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: 1.134568603671548
    gauge_x_over_l: 0.5053861296260549
    margin_min_m: -0.4819529362470599
    margin_ratio: -65.83992846668991
    level_margin_min_m: 0.007320070775758697
- slope_deg: 10.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 0.49887914025455204
  x_over_l: 1.0702418208292512
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -10.782543538580422
  d_right_ankle_deg: -10.782543538580425
  within_range: true
  feasible: true
  torso_tilt_deg: 10.782543413956027
  swing_clearance_m: 0.0392945694123448
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0703409426826822
    gauge_x_over_l: 1.117743863738806
    margin_min_m: 0.008422947439293128
    margin_ratio: 0.9896040618410501
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0708615818150775
    gauge_x_over_l: 1.1171696597180278
    margin_min_m: 0.008382570432516015
    margin_ratio: 1.0123074668349996
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0698952097389167
    gauge_x_over_l: 1.1187517640487465
    margin_min_m: 0.008281451360362223
    margin_ratio: 0.9940629718690254
    level_margin_min_m: 0.008330912220572442
- slope_deg: 10.0
  pp: 3
  method: torso
  reference_x_over_l: 1.118520564700881
  uncorrected_x_over_l: 0.551484297057355
  x_over_l: 1.118520564700881
  d_hip_pair_deg: -22.23642810091193
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 17.038441727245697
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.007862403301938665
  - seed: 1
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.0073197932472116155
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: -0.10159030133816462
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
    true_x_over_l: 1.2497999460072942
    gauge_x_over_l: 1.2508031885454627
    margin_min_m: 0.08484943510615843
    margin_ratio: 1.0007721223880437
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.250526283277183
    gauge_x_over_l: 1.250430061651722
    margin_min_m: 0.08483452157225087
    margin_ratio: 1.0004713546588455
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.249958219134732
    gauge_x_over_l: 1.2493780586699903
    margin_min_m: 0.08480357598502625
    margin_ratio: 0.9996403243506683
    level_margin_min_m: 0.08483408874097963
- slope_deg: 10.0
  pp: 5
  method: torso
  reference_x_over_l: 1.507168968225916
  uncorrected_x_over_l: 0.9431276267470725
  x_over_l: 1.507168968225916
  d_hip_pair_deg: -22.515464823647715
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 32.71967115542219
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.5069855324874744
    gauge_x_over_l: 1.5067510652565885
    margin_min_m: 0.007470187561321487
    margin_ratio: 1.029568273786659
    level_margin_min_m: 0.0072556505008131355
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 1.66063536498597
    gauge_x_over_l: 1.0013384645761425
    margin_min_m: -0.5439138238721024
    margin_ratio: -73.0042338846794
    level_margin_min_m: 0.007450442185740788
  - seed: 2
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 1.688079753723743
    gauge_x_over_l: 0.9814814814814814
    margin_min_m: -0.535813078714446
    margin_ratio: -73.35598151716358
    level_margin_min_m: 0.007304286134990617
- slope_deg: 10.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 0.998879140254552
  x_over_l: 1.5702418208292512
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -10.782543538580425
  d_right_ankle_deg: -10.782543538580422
  within_range: true
  feasible: true
  torso_tilt_deg: 10.782543413956027
  swing_clearance_m: 0.0392945694123448
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0321442172305368
    gauge_x_over_l: 1.6180947911638146
    margin_min_m: 0.008250674108426094
    margin_ratio: 1.0014819948158618
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0343760350730953
    gauge_x_over_l: 1.6211264127434095
    margin_min_m: 0.008707439345234689
    margin_ratio: 1.013048684963285
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.033416936473028
    gauge_x_over_l: 1.6177961828560647
    margin_min_m: 0.008756751033784323
    margin_ratio: 1.0117293151947215
    level_margin_min_m: 0.008655231100127768
- slope_deg: 10.0
  pp: 7
  method: torso
  reference_x_over_l: 1.618520564700881
  uncorrected_x_over_l: 1.051484297057355
  x_over_l: 1.618520564700881
  d_hip_pair_deg: -22.23642810091193
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 17.038441727245697
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: 0.7841934640627048
    gauge_x_over_l: 1.149705489779152
    margin_min_m: -0.544856323369997
    margin_ratio: -71.82529794624502
    level_margin_min_m: 0.007585855387300649
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: -0.5443723990766848
  - seed: 2
    fell: true
    fall_reason: ground contact with 15
    true_x_over_l: 0.8236426121225003
    gauge_x_over_l: 1.4952159440081938
    margin_min_m: -0.5778682340201025
    margin_ratio: -75.90013064454222
    level_margin_min_m: 0.00761353411532837
- slope_deg: 10.0
  pp: 2
  method: torso
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: 0.49887914025455204
  x_over_l: 1.070241820829251
  d_hip_pair_deg: -22.35554487445456
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.355544749829967
  swing_clearance_m: 0.040000835798199644
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0704945818604612
    gauge_x_over_l: 1.11757548239523
    margin_min_m: 0.008422719256477805
    margin_ratio: 0.9895772528596913
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0707406418872403
    gauge_x_over_l: 1.1160153976577412
    margin_min_m: 0.008452827923346324
    margin_ratio: 1.0207919982971787
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.070040727451434
    gauge_x_over_l: 1.1190275376928058
    margin_min_m: 0.00833055133178157
    margin_ratio: 0.9999566807594034
    level_margin_min_m: 0.008330912220572442
- slope_deg: 10.0
  pp: 6
  method: torso
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 0.998879140254552
  x_over_l: 1.570241820829251
  d_hip_pair_deg: -22.35554487445456
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 22.355544749829967
  swing_clearance_m: 0.040000835798199644
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0695301966061332
    gauge_x_over_l: 1.6146183505824938
    margin_min_m: 0.0083276139942396
    margin_ratio: 1.0108210996347908
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.071320571147429
    gauge_x_over_l: 1.620019371513152
    margin_min_m: 0.008589063441070048
    margin_ratio: 0.9992764897988181
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0705811037936819
    gauge_x_over_l: 1.6148497771709005
    margin_min_m: 0.008660894953703657
    margin_ratio: 1.000654385019922
    level_margin_min_m: 0.008655231100127768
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
  reference_x_over_l: 1.007168968225916
  uncorrected_x_over_l: -0.15711263161220945
  x_over_l: 1.0071689682259164
  d_hip_pair_deg: -45.4966483954066
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 55.70085472718102
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: -0.008124437421142537
  - seed: 1
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: -0.008103372466805649
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.007320070775758697
- slope_deg: 20.0
  pp: 2
  method: ankle
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: -0.10915232443529654
  x_over_l: 1.0702418208292515
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -21.500864674112876
  d_right_ankle_deg: -21.500864674113355
  within_range: true
  feasible: true
  torso_tilt_deg: 21.500864549488277
  swing_clearance_m: 0.037217213163105625
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0709063703832418
    gauge_x_over_l: 1.11881398031465
    margin_min_m: 0.008208451548653725
    margin_ratio: 0.9644031442103946
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0704832770500408
    gauge_x_over_l: 1.1151058607383866
    margin_min_m: 0.008335614307364014
    margin_ratio: 1.0066368868514872
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0703269112272942
    gauge_x_over_l: 1.1191225782014202
    margin_min_m: 0.008234408427507717
    margin_ratio: 0.9884161793439118
    level_margin_min_m: 0.008330912220572442
- slope_deg: 20.0
  pp: 3
  method: torso
  reference_x_over_l: 1.118520564700881
  uncorrected_x_over_l: -0.05194309515658757
  x_over_l: 1.1185205647008813
  d_hip_pair_deg: -44.584852448248725
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 39.386866074577384
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.007862403301938665
  - seed: 1
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.0073197932472116155
  - seed: 2
    fell: true
    fall_reason: ground contact with 8
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: -0.10159030133816462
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
    true_x_over_l: 1.2498603460861182
    gauge_x_over_l: 1.2509039549834884
    margin_min_m: 0.08484527491722708
    margin_ratio: 1.0007230542816838
    level_margin_min_m: 0.08478397150361323
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.250621071034141
    gauge_x_over_l: 1.2512241228408045
    margin_min_m: 0.08477451291738727
    margin_ratio: 0.9997636599714711
    level_margin_min_m: 0.08479455326452491
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.2500346767267385
    gauge_x_over_l: 1.250092915852358
    margin_min_m: 0.08479509303428104
    margin_ratio: 0.9995403297509607
    level_margin_min_m: 0.08483408874097963
- slope_deg: 20.0
  pp: 5
  method: torso
  reference_x_over_l: 1.507168968225916
  uncorrected_x_over_l: 0.3428873683877909
  x_over_l: 1.5071689682259164
  d_hip_pair_deg: -45.496648395406595
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 55.70085472718102
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with torso
    true_x_over_l: 1.7331667728873892
    gauge_x_over_l: 1.0250213286272551
    margin_min_m: -0.5177607828438017
    margin_ratio: -71.3596641384224
    level_margin_min_m: 0.0072556505008131355
  - seed: 1
    fell: true
    fall_reason: ground contact with torso
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.007450442185740788
  - seed: 2
    fell: true
    fall_reason: ground contact with torso
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.007304286134990617
- slope_deg: 20.0
  pp: 6
  method: ankle
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 0.39084767556470346
  x_over_l: 1.5702418208292515
  d_hip_pair_deg: 0.0
  d_left_ankle_deg: -21.500864674113355
  d_right_ankle_deg: -21.500864674112876
  within_range: true
  feasible: true
  torso_tilt_deg: 21.500864549488277
  swing_clearance_m: 0.037217213163105625
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 0.9966214051518753
    gauge_x_over_l: 1.617940391180886
    margin_min_m: 0.008264886354311546
    margin_ratio: 1.0032071033552525
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 0.9985058780966464
    gauge_x_over_l: 1.6193146212696985
    margin_min_m: 0.008412647498307996
    margin_ratio: 0.9787517486279869
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 0.9977232105094254
    gauge_x_over_l: 1.6149646008128191
    margin_min_m: 0.008646614595604538
    margin_ratio: 0.9990044743550403
    level_margin_min_m: 0.008655231100127768
- slope_deg: 20.0
  pp: 7
  method: torso
  reference_x_over_l: 1.618520564700881
  uncorrected_x_over_l: 0.4480569048434121
  x_over_l: 1.6185205647008813
  d_hip_pair_deg: -44.584852448248725
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 39.386866074577384
  swing_clearance_m: null
  hold:
  - seed: 0
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.007585855387300649
  - seed: 1
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: -0.5443723990766848
  - seed: 2
    fell: true
    fall_reason: ground contact with 17
    true_x_over_l: .nan
    gauge_x_over_l: .nan
    margin_min_m: .nan
    margin_ratio: .nan
    level_margin_min_m: 0.00761353411532837
- slope_deg: 20.0
  pp: 2
  method: torso
  reference_x_over_l: 1.070241820829251
  uncorrected_x_over_l: -0.10915232443529654
  x_over_l: 1.070241820829251
  d_hip_pair_deg: -44.926377644198254
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 44.926377519573556
  swing_clearance_m: 0.04000083579819995
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.07076753002464
    gauge_x_over_l: 1.1183043077925312
    margin_min_m: 0.00836457696018942
    margin_ratio: 0.9827461699179485
    level_margin_min_m: 0.008511431757488096
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0707166615127113
    gauge_x_over_l: 1.1142194802655827
    margin_min_m: 0.008306427222563176
    margin_ratio: 1.0031121560881853
    level_margin_min_m: 0.008280656526938693
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.069983199636513
    gauge_x_over_l: 1.1190781807962713
    margin_min_m: 0.008313364169496563
    margin_ratio: 0.9978936218974261
    level_margin_min_m: 0.008330912220572442
- slope_deg: 20.0
  pp: 6
  method: torso
  reference_x_over_l: 1.570241820829251
  uncorrected_x_over_l: 0.39084767556470346
  x_over_l: 1.570241820829251
  d_hip_pair_deg: -44.926377644198254
  d_left_ankle_deg: 0.0
  d_right_ankle_deg: 0.0
  within_range: true
  feasible: true
  torso_tilt_deg: 44.926377519573556
  swing_clearance_m: 0.04000083579819996
  hold:
  - seed: 0
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0695548737095995
    gauge_x_over_l: 1.614177375491441
    margin_min_m: 0.008243833493096873
    margin_ratio: 1.0006516683485154
    level_margin_min_m: 0.008238464746381296
  - seed: 1
    fell: false
    fall_reason: ''
    true_x_over_l: 1.071252281175657
    gauge_x_over_l: 1.617949624190566
    margin_min_m: 0.008476783094718022
    margin_ratio: 0.9862134694653614
    level_margin_min_m: 0.008595282215434952
  - seed: 2
    fell: false
    fall_reason: ''
    true_x_over_l: 1.0709191559431686
    gauge_x_over_l: 1.6169699679228386
    margin_min_m: 0.008550571096698364
    margin_ratio: 0.9879078903591773
    level_margin_min_m: 0.008655231100127768
