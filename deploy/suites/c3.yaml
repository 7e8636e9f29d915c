suite: c3
version: 1
seed: 2003
generator: "make_suites v1: challenging_scene(n_objects=3, n_targets=1, shapes=default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04771998198208803
        size_b: 0.06227702107869358
        thickness: 0.011985489051516448
        pose: {x: 0.023495783659385473, y: 0.10221912585499116, yaw: 1.7978971554288616}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09453799651550304
        size_b: 0.09637823283231722
        thickness: 0.013566601730767267
        pose: {x: 0.0398255887788056, y: -0.06474330656657633, yaw: -1.5742100012268783}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08943660030423256
        size_b: 0.04764879341068406
        thickness: 0.015559159719550304
        pose: {x: 0.11703242383501705, y: -0.08489735778207091, yaw: 1.8448153094631623}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06069197749050495
        size_b: 0.05693960810320747
        thickness: 0.019380184282226563
        pose: {x: 0.06233537797887703, y: 0.04230701457285413, yaw: 1.6702234210563027}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05971691777325057
        size_b: 0.07055776471283068
        thickness: 0.017389482663339367
        pose: {x: 0.057970108059526695, y: 0.10939670424574072, yaw: -2.618998708533521}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0400459733595434
        size_b: 0.0838563020753441
        thickness: 0.019550241463834758
        pose: {x: 0.12468285499638276, y: 0.04609027522247941, yaw: 1.8803336465883138}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.057047789246530735
        size_b: 0.09890956081638241
        thickness: 0.015042440824510627
        pose: {x: -0.08041108797087773, y: 0.04853474132392972, yaw: -2.815163713563563}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08409443461181945
        size_b: 0.0723851276693387
        thickness: 0.018411056323334566
        pose: {x: -0.07185844753916298, y: -0.0637518129242645, yaw: 1.496262135964944}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06608900720517058
        size_b: 0.05545822358450196
        thickness: 0.012446309833230737
        pose: {x: 0.025624020226569382, y: -0.07058775696062829, yaw: 2.6732055659104157}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06849465894857881
        size_b: 0.05842901366707848
        thickness: 0.014451080530115538
        pose: {x: 0.06321112497574524, y: 0.0491709102455794, yaw: -2.536122872111129}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.051052260193293265
        size_b: 0.07996600056543153
        thickness: 0.010970105018322381
        pose: {x: 0.07242371163430246, y: 0.11615759482494731, yaw: 2.735838115838427}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06864544794268675
        size_b: 0.06736896417247702
        thickness: 0.014414783125571318
        pose: {x: 0.13430162792770706, y: 0.033458695933647725, yaw: -0.31628997592453745}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.049502609977824165
        size_b: 0.0553762331806238
        thickness: 0.012380407526721598
        pose: {x: -0.10382192169983852, y: 0.09633606771497441, yaw: -0.17015238660401488}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08851478909348001
        size_b: 0.05442440668009417
        thickness: 0.010762229329906801
        pose: {x: -0.11630812901915358, y: 0.04292886404267232, yaw: -3.1358765838850498}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07696239862668414
        size_b: 0.04944210681551059
        thickness: 0.010437026404891967
        pose: {x: 0.1278505459534116, y: 0.05601936831307413, yaw: 2.9383388433414517}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05422603658743572
        size_b: 0.06294095138027518
        thickness: 0.017024767474964855
        pose: {x: 0.0930611882282519, y: -0.05455770323107125, yaw: -0.9099816343183251}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08501551779855224
        size_b: 0.0848133751597053
        thickness: 0.014923919760398635
        pose: {x: -0.054002103116237626, y: 0.09524479864784036, yaw: -0.7847914362640855}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08780964917046583
        size_b: 0.08465503268641072
        thickness: 0.015033589454058919
        pose: {x: -0.04104414992789565, y: -0.0772023059584705, yaw: 0.5811035651722749}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0821447054798386
        size_b: 0.06576261956076788
        thickness: 0.018614892947289227
        pose: {x: -0.08348846703147197, y: 0.08544133122162646, yaw: 1.5852113235656269}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04775339247409784
        size_b: 0.048966537556163606
        thickness: 0.01895198865491349
        pose: {x: -0.015143857722111534, y: 0.014694878739991264, yaw: 1.046048130295584}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041200570625063375
        size_b: 0.04590367505815823
        thickness: 0.018764274942006533
        pose: {x: -0.07095268000841375, y: 0.012572725890298814, yaw: 1.5504847754418414}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05774370011407728
        size_b: 0.05116044525931346
        thickness: 0.011972223691228528
        pose: {x: 0.0017080253348086077, y: 0.09580903583304101, yaw: 1.3418538222405791}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.046667829473159554
        size_b: 0.06708956382828328
        thickness: 0.0182868820351862
        pose: {x: 0.1495451992911031, y: 0.006523379510653609, yaw: 2.937039333792293}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09755157498126087
        size_b: 0.045977372678180736
        thickness: 0.014737606130330217
        pose: {x: 0.008495941594085954, y: 0.017188695742801574, yaw: -0.7968977148549845}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05149985374492863
        size_b: 0.05297649361485194
        thickness: 0.011141762267013468
        pose: {x: 0.009240722774116809, y: 0.10772952146379078, yaw: 0.39541476710906087}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08437281891107551
        size_b: 0.07488087026953735
        thickness: 0.014631334690186303
        pose: {x: 0.0024259594410019902, y: 0.030898081516387926, yaw: -2.418041510841441}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054415372869733566
        size_b: 0.0802058038227499
        thickness: 0.013522977591062338
        pose: {x: 0.06926147155597527, y: 0.045088298042648516, yaw: 0.29409619054735536}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.048405366618593584
        size_b: 0.053863488652081196
        thickness: 0.01129140407277534
        pose: {x: -0.09777125308746598, y: 0.003417222770790679, yaw: 1.3110717836320074}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08798147575166809
        size_b: 0.0768497668503956
        thickness: 0.015933108504434933
        pose: {x: 0.04617243932378003, y: -0.002929951019165688, yaw: -0.9959075714634862}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05312775741196082
        size_b: 0.09146567516130971
        thickness: 0.01595043022961481
        pose: {x: -0.10683803379051962, y: 0.09062683834002, yaw: 1.9155481592577592}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04317331194224863
        size_b: 0.06792357722854944
        thickness: 0.011297062996155615
        pose: {x: 0.042197796293832905, y: 0.09581061647978129, yaw: -1.7398359500131497}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05780984244850377
        size_b: 0.0695593945770092
        thickness: 0.019728359904874447
        pose: {x: 0.14172354284667005, y: 0.04344959909357207, yaw: 3.0004684712627414}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09959529351497305
        size_b: 0.06515341781939532
        thickness: 0.016437745261946725
        pose: {x: 0.06940759942034819, y: 0.047860151963667635, yaw: 3.0846191007402917}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06394635001078687
        size_b: 0.05256309559451318
        thickness: 0.016028096206672
        pose: {x: 0.07605263425104383, y: -0.06477789341909942, yaw: 0.2360652667575014}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09586430024529156
        size_b: 0.07235243932897296
        thickness: 0.019091172546971884
        pose: {x: 0.08653016967572645, y: 0.028352112404130516, yaw: 1.3381931243162075}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04626621098979197
        size_b: 0.09057487323971003
        thickness: 0.01102897512678493
        pose: {x: 0.14587367158201495, y: -0.05652387206407593, yaw: 3.0528629536578453}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04837562607505948
        size_b: 0.0684781806979809
        thickness: 0.015999297486451264
        pose: {x: -0.09060305996157297, y: 0.10881366622930137, yaw: 2.080567135291262}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08536490271376487
        size_b: 0.046082523219675
        thickness: 0.010298653927814068
        pose: {x: 0.026185468734766147, y: 0.06758035105206461, yaw: 1.3304472961616725}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0412861564347099
        size_b: 0.044736544854632763
        thickness: 0.012862403844833165
        pose: {x: -0.09694471583637111, y: 0.05908523860677392, yaw: 2.0029737581250613}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.055437641771972176
        size_b: 0.07062996159676507
        thickness: 0.015748027538531228
        pose: {x: 0.061551386566513266, y: 0.00923051081314867, yaw: -2.965682126231026}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04641306267686469
        size_b: 0.08882434789234492
        thickness: 0.012250915992999977
        pose: {x: 0.15197044113018718, y: -0.10615025336028354, yaw: 1.5609357570163338}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08621824382096203
        size_b: 0.061018041915580815
        thickness: 0.017249865911139802
        pose: {x: 0.07508401553880303, y: -0.09719484831735105, yaw: 3.1126760039476205}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05042391955903627
        size_b: 0.07071461620424264
        thickness: 0.015546910755167846
        pose: {x: -0.05441437282209749, y: 0.1039135319436834, yaw: 3.099456738836029}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05566923318371065
        size_b: 0.08855768508618371
        thickness: 0.011319918079325456
        pose: {x: 0.037919953181465973, y: 0.012747173656038094, yaw: -2.8916140774480983}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08141095078829425
        size_b: 0.07726179939894541
        thickness: 0.01407331818095099
        pose: {x: -0.03986177707061342, y: 0.03765789251070445, yaw: 2.9793831868881737}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07946596043449201
        size_b: 0.049757094428146714
        thickness: 0.012608994673575895
        pose: {x: 0.003935649718804349, y: 0.09524221788088805, yaw: -1.4834248040427074}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0812937365847426
        size_b: 0.0628625794359678
        thickness: 0.015498473710545621
        pose: {x: -0.01830631912554273, y: -0.04540678374883683, yaw: 0.06651909549487112}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.047169892550449614
        size_b: 0.050205167627019646
        thickness: 0.011639061830076304
        pose: {x: 0.07445574924707898, y: -0.025916824824855984, yaw: -2.730904714661592}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0646945785138405
        size_b: 0.054998441627069634
        thickness: 0.01800640489589389
        pose: {x: -0.0053746044564996764, y: -0.04741779030879295, yaw: -0.17194410383264858}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.056567986845709475
        size_b: 0.060335465632765484
        thickness: 0.013044279961767104
        pose: {x: 0.0812258932361514, y: -0.042308173098372724, yaw: 3.0749939851687103}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06595708170932797
        size_b: 0.09488086423379297
        thickness: 0.018119002945758488
        pose: {x: -0.0025940097280408307, y: 0.07944523444634198, yaw: -3.0821282239403405}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04776762352369026
        size_b: 0.058063512073394496
        thickness: 0.015226170782511712
        pose: {x: -0.13886848353024878, y: -0.07319722742909861, yaw: -0.26873147291032495}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06641704367389663
        size_b: 0.05316895269941252
        thickness: 0.017323111615586174
        pose: {x: -0.13739872472908607, y: -0.013559351766056285, yaw: 1.0443410876080081}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05666185786511409
        size_b: 0.08937498578793794
        thickness: 0.013440397796101846
        pose: {x: 0.09263003913415352, y: -0.0642771562844262, yaw: 0.4100465191393372}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07448443533289682
        size_b: 0.06406963132882165
        thickness: 0.01294988011737342
        pose: {x: -0.0495252654669657, y: 0.07113919954721933, yaw: -0.02542109764685163}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07641569467157763
        size_b: 0.051020046765230045
        thickness: 0.01278333875648933
        pose: {x: -0.06653595670573775, y: -0.07463969985407126, yaw: 2.1553336348438776}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.045695071955896005
        size_b: 0.05294299948462698
        thickness: 0.01131508170460783
        pose: {x: 0.14988429642299345, y: -0.05360306898014981, yaw: 0.4014431506599103}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08657932919523316
        size_b: 0.05662906725594653
        thickness: 0.01621736331967419
        pose: {x: 0.1391516454047329, y: 0.04399853079617751, yaw: -1.6452072651864902}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06372983947814109
        size_b: 0.04352939882358349
        thickness: 0.01719736170338953
        pose: {x: 0.07116842044506236, y: 0.041337114243951645, yaw: 0.38626515973470177}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04479902379918558
        size_b: 0.07827155041312964
        thickness: 0.010599624435006895
        pose: {x: 0.0679994162838884, y: 0.0998225327303695, yaw: -1.7264049135267143}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.050068114772212936
        size_b: 0.05809116578199542
        thickness: 0.010235011437118403
        pose: {x: 0.10905939847641574, y: 0.012467732088162866, yaw: -2.160411533316391}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07603721272957162
        size_b: 0.0992107187215592
        thickness: 0.015413770380862989
        pose: {x: 0.0056636267851530465, y: 0.10248618307047476, yaw: -1.5170940299838849}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05945112390493727
        size_b: 0.09637324932439337
        thickness: 0.011691408728211443
        pose: {x: 0.016837969184035656, y: 0.02684125994976494, yaw: -2.113134470162094}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04706035200275997
        size_b: 0.09824568156381619
        thickness: 0.010826418508699726
        pose: {x: 0.128784603719456, y: -0.0780973623202596, yaw: -2.6405105122172032}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05551387695369482
        size_b: 0.06521881072069345
        thickness: 0.010609911076891493
        pose: {x: 0.02138073451093694, y: 0.01861506702495812, yaw: -1.0071150899068377}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08298311306908623
        size_b: 0.0724772503926916
        thickness: 0.010321840132985769
        pose: {x: 0.017999199957492384, y: -0.07365565349349107, yaw: -0.0231065179310872}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06589478722105231
        size_b: 0.06570773841743065
        thickness: 0.01368600003356341
        pose: {x: 0.012818718406410043, y: 0.07907547578242549, yaw: 3.103258560798471}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08342426740486075
        size_b: 0.07174781927893231
        thickness: 0.015289011539446451
        pose: {x: 0.0001567864094436655, y: -0.03360013669101296, yaw: -1.9796428189606812}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08231534068904109
        size_b: 0.07036888257458143
        thickness: 0.011673313745830607
        pose: {x: 0.09699693496756445, y: -0.011809842017474016, yaw: 1.5148207517577124}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07336439877222614
        size_b: 0.07782792996781784
        thickness: 0.01402288628241467
        pose: {x: 0.08976587179668821, y: -0.06000466078273981, yaw: 2.16458895636144}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05950827618866951
        size_b: 0.04120443056393358
        thickness: 0.01827018710562379
        pose: {x: 0.027761392913241725, y: 0.03816842625518431, yaw: -0.24909064214111565}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07332330343348324
        size_b: 0.07011209800021254
        thickness: 0.016751076976044867
        pose: {x: 0.0053172637241162835, y: -0.05375110716070554, yaw: -1.568108925277375}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08484169725466134
        size_b: 0.05676403145407394
        thickness: 0.01409253194279916
        pose: {x: 0.039781160714623405, y: -0.11427239152222554, yaw: -2.476264362698755}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.059949810983365395
        size_b: 0.09014033616819322
        thickness: 0.01046541606043205
        pose: {x: -0.06043418277885862, y: -0.03532588767740385, yaw: 1.7802168789310002}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052132051105274066
        size_b: 0.051540115829338665
        thickness: 0.010935414649141188
        pose: {x: -0.05170397493931991, y: -0.1100680698014777, yaw: -1.9808472292297377}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08055061400683397
        size_b: 0.09671262714511689
        thickness: 0.011382122240222054
        pose: {x: 0.1046658917609333, y: 0.08121012666865413, yaw: -2.962931182082885}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.061193521541737655
        size_b: 0.09849886531390187
        thickness: 0.017734677721553897
        pose: {x: 0.09419215855330684, y: -0.012539574696268568, yaw: 3.1204053125708118}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0414729864797807
        size_b: 0.056185770271865026
        thickness: 0.010205609728549793
        pose: {x: 0.15418421008207875, y: -0.013227121908481456, yaw: 3.033973632076508}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06778196329082
        size_b: 0.078643254219324
        thickness: 0.013863639722277927
        pose: {x: 0.025874635144812502, y: -0.0036199107925397322, yaw: -0.0605808475504972}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06576629393474354
        size_b: 0.08421889271099958
        thickness: 0.01568656998895633
        pose: {x: 0.11361500094468982, y: 0.007705814586527467, yaw: -2.209831469213225}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05099621293174422
        size_b: 0.051693425095068864
        thickness: 0.017504861097374272
        pose: {x: 0.009646829036123298, y: 0.061104013198471314, yaw: 1.8518295654360166}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05317719166807147
        size_b: 0.08517922765249752
        thickness: 0.019637102583586957
        pose: {x: -0.044255133191701074, y: 0.09460311681485863, yaw: 0.916195280290018}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08765204061193038
        size_b: 0.09576011845631832
        thickness: 0.015740469335474776
        pose: {x: -0.06359845922109818, y: 5.8581261078272107e-05, yaw: 1.9200997379117286}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.052346155657090054
        size_b: 0.09783908424984553
        thickness: 0.019899696499761164
        pose: {x: 0.05212912946553264, y: 0.00966201997541081, yaw: -2.4748067742177273}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0940386415374316
        size_b: 0.051959432034572386
        thickness: 0.01701469585181245
        pose: {x: 0.08926389215292728, y: 0.026085681255615514, yaw: -1.0695010764196082}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.046699076413958505
        size_b: 0.06526886668106716
        thickness: 0.01136167361523855
        pose: {x: -0.01758353398481453, y: 0.10392314611741181, yaw: 1.6410208615393582}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08464064433308312
        size_b: 0.09353639808130632
        thickness: 0.013105705072588587
        pose: {x: -0.02502514561494046, y: 0.03819330902542259, yaw: -2.5135392290692815}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0506782934637949
        size_b: 0.05935798089784234
        thickness: 0.01763996659902537
        pose: {x: -0.011613824314002444, y: -0.05041740779997424, yaw: 0.18745067980012742}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07617240725688065
        size_b: 0.05526369781263863
        thickness: 0.010180551869553882
        pose: {x: -0.09625627443794996, y: -0.046152446602881717, yaw: 2.602643210421631}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09999573632983208
        size_b: 0.09627088110635718
        thickness: 0.018430432785222987
        pose: {x: -0.09311321822461731, y: 0.03934445696081267, yaw: -0.24826196009300583}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09052489631480798
        size_b: 0.0952027229839807
        thickness: 0.018712969948623977
        pose: {x: 0.013897976151388373, y: 0.045631883940861616, yaw: -0.5947076581372972}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06138913036970167
        size_b: 0.0408238125144758
        thickness: 0.010703191056469403
        pose: {x: 0.05369691588838749, y: -0.05501488593361514, yaw: 2.1044087842544528}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05198183683416874
        size_b: 0.05200113215477603
        thickness: 0.01952218514359364
        pose: {x: 0.00794928187177879, y: -0.07472903771046023, yaw: -0.31189562970393503}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.059420914762997566
        size_b: 0.04644760840904441
        thickness: 0.017896879806797234
        pose: {x: 0.026805664926865345, y: 0.0904805417157401, yaw: -2.0719399508849285}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05023067981071469
        size_b: 0.056386739437400454
        thickness: 0.012518171501281745
        pose: {x: 0.10453666290654656, y: -0.013535109427735337, yaw: -2.004789977243499}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09990547105871816
        size_b: 0.06431811578551236
        thickness: 0.01992859899577174
        pose: {x: 0.011501733012408949, y: -0.0005271223967419914, yaw: -0.6712596247746183}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09386860230967622
        size_b: 0.04302032949009499
        thickness: 0.011551367561869924
        pose: {x: -0.022263322601824787, y: -0.006166186728954248, yaw: -2.2836668978954155}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07714168488297143
        size_b: 0.08794718168868972
        thickness: 0.01880436980804731
        pose: {x: -0.031985468465728466, y: 0.09079285858513814, yaw: 0.14198223061310555}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09319529016479305
        size_b: 0.05726913796048849
        thickness: 0.019303720720275468
        pose: {x: 0.1061719776543463, y: -0.01788147569283124, yaw: 2.8604389505114582}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08646776423166341
        size_b: 0.07390088324155378
        thickness: 0.015046365150203491
        pose: {x: 0.02688675650930361, y: 0.02814150871082316, yaw: 1.8600099582447571}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05051131679471519
        size_b: 0.09731532729671227
        thickness: 0.012322696038342058
        pose: {x: 0.013493910164280434, y: 0.10739214272171001, yaw: -0.19273138491543929}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0759992319534796
        size_b: 0.04727572996914861
        thickness: 0.01511414177634408
        pose: {x: 0.12896536880183937, y: 0.03250113920367337, yaw: 0.8985356013714423}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06919126754187704
        size_b: 0.07400423088520856
        thickness: 0.015846281062721044
        pose: {x: -0.04663248775701167, y: 0.048597795240559516, yaw: -2.4713986701710526}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09994077419781948
        size_b: 0.09024124651004753
        thickness: 0.011527343126375291
        pose: {x: 0.06571789972709138, y: -0.017122851336376164, yaw: -0.7830899414631949}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0428385145326155
        size_b: 0.07993243992026262
        thickness: 0.017016306535218663
        pose: {x: -0.05069652290650417, y: -0.013610497657547016, yaw: -0.11292574698994606}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07079479491095989
        size_b: 0.04625238632588296
        thickness: 0.010464069763516553
        pose: {x: 0.0831347330707701, y: -0.09529526133699034, yaw: -0.7249405865460479}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04550973336935769
        size_b: 0.05965665920844811
        thickness: 0.01945297695684502
        pose: {x: 0.15214029105290897, y: -0.08080852682145336, yaw: -1.0925060003496516}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.059886719930082336
        size_b: 0.07941224842287314
        thickness: 0.016379205972795574
        pose: {x: 0.08399916854986017, y: 0.0013434182829479419, yaw: 0.3465268230640164}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.059272649684013495
        size_b: 0.04188660392486391
        thickness: 0.015591721687825348
        pose: {x: 0.10979471620878911, y: -0.05480009975248399, yaw: -2.415969143838115}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09910370975464136
        size_b: 0.043433888781870565
        thickness: 0.013977032146166314
        pose: {x: -0.14322984840515235, y: 0.08133060729290473, yaw: 0.5648679210962158}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.042800001033134485
        size_b: 0.04502071337752294
        thickness: 0.010418253025514766
        pose: {x: -0.14392935477642352, y: -0.05724954406065384, yaw: -0.32668911290932856}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0565403082068516
        size_b: 0.04138208354233878
        thickness: 0.01150707075687458
        pose: {x: -0.11121797342034825, y: -0.05188272190825717, yaw: -1.6535342438490426}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09136652122976513
        size_b: 0.0837294247924763
        thickness: 0.018595228811874254
        pose: {x: 0.09087263746475296, y: -0.07285931225213452, yaw: 1.2850944885914632}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.043446294300931144
        size_b: 0.09393035011611384
        thickness: 0.012265639544325175
        pose: {x: -0.0964323371127523, y: 0.07397838499457644, yaw: 0.01716706427113479}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05313366177481575
        size_b: 0.08200442850555399
        thickness: 0.016442600574292723
        pose: {x: 0.13199016791442705, y: -0.09505281202059881, yaw: -1.454547498902304}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05076048318644481
        size_b: 0.07913500441814518
        thickness: 0.014037346604666556
        pose: {x: 0.01892178658295668, y: -0.09265065949610017, yaw: 1.6292454346017289}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08547488879247112
        size_b: 0.06267595119610994
        thickness: 0.013379702823453864
        pose: {x: 0.014958271068044099, y: 0.04728191801751913, yaw: 2.7170164877992384}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06418857858891613
        size_b: 0.0992505610522802
        thickness: 0.012995424744739296
        pose: {x: 0.06506922076870492, y: -0.017329879383407215, yaw: 0.7664809680313431}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06020341043792764
        size_b: 0.04977418485520886
        thickness: 0.01506406647201403
        pose: {x: 0.14952562490576105, y: 0.0001833113844606528, yaw: -2.108037066863501}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07375639828669628
        size_b: 0.07113917291530364
        thickness: 0.015891157204001097
        pose: {x: 0.042445371799053236, y: 0.07256567360063602, yaw: 1.863515136793307}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06256114511220422
        size_b: 0.08391775497328562
        thickness: 0.017623929228430344
        pose: {x: 0.010209210296682841, y: -0.06068257305675581, yaw: -1.057967751301795}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04122891372643817
        size_b: 0.09470425024171313
        thickness: 0.015126906629477695
        pose: {x: 0.10068639141087857, y: -0.061927848419590814, yaw: -0.5654287759538348}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06062513037343388
        size_b: 0.08509110307386383
        thickness: 0.01446953743035206
        pose: {x: 0.0295986483730731, y: 0.04757964878226291, yaw: -2.8265094613789103}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07976486219244613
        size_b: 0.0999843188815886
        thickness: 0.014221653313207055
        pose: {x: 0.08032257158799658, y: 0.060021129998340014, yaw: 1.905400852764144}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042672099664289365
        size_b: 0.08738767424511043
        thickness: 0.013721451659895327
        pose: {x: 0.12301867306578174, y: -0.04933693533277649, yaw: 1.2157803156766835}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07237505375670963
        size_b: 0.04223357524698565
        thickness: 0.014387012527569545
        pose: {x: 0.0726205505810236, y: -0.04670248524513225, yaw: -2.24055889763058}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08330998466061326
        size_b: 0.05894592890791904
        thickness: 0.018198241158041438
        pose: {x: 0.04154076397054115, y: 0.09515143584488352, yaw: -0.2402805103160146}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.086840435336864
        size_b: 0.09361524984615338
        thickness: 0.016972727826613472
        pose: {x: 0.021064250857057487, y: -0.01013715313059299, yaw: 0.712501461260584}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09897204300502513
        size_b: 0.048643813720399096
        thickness: 0.019902877038914316
        pose: {x: 0.15282233323536937, y: -0.0026048461026555135, yaw: -1.0254318516676353}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08720430574942503
        size_b: 0.06599685898753344
        thickness: 0.016260996338889694
        pose: {x: 0.014816807935504609, y: -0.09548385950859441, yaw: -1.3115829019627256}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05160807726876936
        size_b: 0.0661095743973717
        thickness: 0.015741647763968965
        pose: {x: -0.07765775749635023, y: -0.006856027952231003, yaw: 0.49446324135367403}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05331368358124155
        size_b: 0.05646821354265502
        thickness: 0.010051286806765562
        pose: {x: -0.08332679561478566, y: -0.09868488339814213, yaw: 1.2560563388926624}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05152184566123211
        size_b: 0.09317378464170162
        thickness: 0.011259301439540601
        pose: {x: 0.0006340292874787989, y: -0.07398618537083593, yaw: 2.4338043979615813}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.054960854446284124
        size_b: 0.0949703186526482
        thickness: 0.01527550666800964
        pose: {x: -0.001215427354631593, y: 0.011430968120546506, yaw: 3.0170957854120477}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04941034696711328
        size_b: 0.08370452440862831
        thickness: 0.01038988475312246
        pose: {x: 0.1154241548782152, y: -0.07508052417903589, yaw: -1.2419082852359895}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09465094154469847
        size_b: 0.05776490608990217
        thickness: 0.010934158450221448
        pose: {x: 0.007212425087035013, y: -0.031984036546131286, yaw: -0.762854141635898}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06799206219075755
        size_b: 0.06548940594801929
        thickness: 0.017223588064942823
        pose: {x: 0.13121093651237023, y: -0.045205914102500355, yaw: 2.154195357356822}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07027750046173284
        size_b: 0.06609508914516032
        thickness: 0.011700700747754296
        pose: {x: -4.7987401766843955e-05, y: 0.0694400350819159, yaw: 1.7099739868992252}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.053915036407417814
        size_b: 0.0579735245665107
        thickness: 0.018519018983177697
        pose: {x: 0.1453069700145316, y: 0.012133711588446713, yaw: -2.342403215430566}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06513888128029056
        size_b: 0.0642950030462935
        thickness: 0.014515306932613076
        pose: {x: 0.047237192686481966, y: 0.10005426277833573, yaw: -2.4879468255098542}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0916689284987502
        size_b: 0.09467653723364128
        thickness: 0.019674405708153826
        pose: {x: 0.05085842943213767, y: -0.005924421881401076, yaw: -0.03242578715668776}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.055852286254170685
        size_b: 0.08299672901381067
        thickness: 0.018130436634661486
        pose: {x: 0.14660028374549222, y: -0.06421895293979264, yaw: 2.489944192654611}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05779251217663112
        size_b: 0.044370051528694485
        thickness: 0.012441038521203773
        pose: {x: 0.09228418826400323, y: -0.0561104661307036, yaw: -1.650048966502326}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.052889376228827154
        size_b: 0.08702430442269672
        thickness: 0.01823073336971156
        pose: {x: 0.09749480939062424, y: 0.006005629763712921, yaw: 0.9151608059233931}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07245172400133831
        size_b: 0.07536441472772552
        thickness: 0.01740637772368017
        pose: {x: 0.0592339314563458, y: 0.0901507078066071, yaw: 0.05737073114154123}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05574393790341367
        size_b: 0.04792700842782372
        thickness: 0.013152768900121384
        pose: {x: 0.052929234846913226, y: 0.034829896745748046, yaw: 1.7677544688238633}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06811154160924535
        size_b: 0.04470009810168001
        thickness: 0.012290380616881865
        pose: {x: 0.13342748028186283, y: 0.04657947293239116, yaw: -2.797605547630337}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08087827497109268
        size_b: 0.04723571505171239
        thickness: 0.014092346292250521
        pose: {x: -0.011315937878646487, y: 0.025315143144321525, yaw: -1.8083079151272656}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054127098858117555
        size_b: 0.0880729047844244
        thickness: 0.019266120121690093
        pose: {x: -0.09110599775797247, y: 0.07676648566861355, yaw: 0.03399924003285193}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04488849720950387
        size_b: 0.07189644024593252
        thickness: 0.018335359957853063
        pose: {x: -0.08899242183938838, y: 0.01752234705647801, yaw: 1.4707131018359911}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08746750881080993
        size_b: 0.09022928765404861
        thickness: 0.012335916895930749
        pose: {x: -0.048529611592995514, y: -0.013004828258230877, yaw: 1.2134117341762467}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.054863544955492484
        size_b: 0.06735961274017307
        thickness: 0.014318241684142492
        pose: {x: 0.04627415983369444, y: -0.033438844169599816, yaw: -1.8931280435131348}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09500714515122799
        size_b: 0.07948327818477008
        thickness: 0.01930537664185951
        pose: {x: -0.046584679937214, y: 0.1028332743157706, yaw: -1.1260772655995757}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06309570944672663
        size_b: 0.06589345860895508
        thickness: 0.01412417230894699
        pose: {x: -0.07381396913150873, y: 0.09230046838084183, yaw: 2.7306592739267037}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0928697514327391
        size_b: 0.046612436247540724
        thickness: 0.01943627969044441
        pose: {x: -0.0104363924172549, y: -0.0048200362815957465, yaw: -1.664607133857849}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08577323515492709
        size_b: 0.05619384006986153
        thickness: 0.010695780404938498
        pose: {x: -0.08735810348558751, y: -0.018090479134804313, yaw: 2.8045997947025914}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04489973201807691
        size_b: 0.06191787625574779
        thickness: 0.01794836482147999
        pose: {x: -0.1253279560741684, y: 0.10066077696663982, yaw: -2.7336459513662437}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05994564940155109
        size_b: 0.08921554753801873
        thickness: 0.017045804351675402
        pose: {x: -0.12667277399216345, y: -0.016879914931700254, yaw: 1.862754351645874}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09620830856570448
        size_b: 0.09610093337316837
        thickness: 0.019029641688316043
        pose: {x: 0.03741975256756622, y: -0.03153701727691063, yaw: 1.6234983670432914}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09964778346858578
        size_b: 0.06265504816891683
        thickness: 0.010896714109128796
        pose: {x: 0.036581742496669546, y: 0.08102445073295411, yaw: 2.7610332619376425}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05927041914998391
        size_b: 0.06344027118145308
        thickness: 0.019195582439235588
        pose: {x: 0.13157800233803144, y: -0.007713132511357329, yaw: -1.7544624962469269}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08983545632645062
        size_b: 0.08222508750441666
        thickness: 0.017652736668025453
        pose: {x: 0.04360849538822367, y: -0.027121942405442745, yaw: 2.0694314828267713}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.047143522302411874
        size_b: 0.09618330736212033
        thickness: 0.018576569181634035
        pose: {x: 0.025177974937943937, y: 0.08451319212665112, yaw: 0.7844129946911886}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0570638300782974
        size_b: 0.09289212098445429
        thickness: 0.016770537741195055
        pose: {x: 0.1514117296618981, y: -0.04224478885713544, yaw: 1.0416079223451113}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09488121044297565
        size_b: 0.08747153781029021
        thickness: 0.01842241696787901
        pose: {x: 0.053849519314149996, y: -0.023450374050521458, yaw: -2.5784356812917246}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08035765371686047
        size_b: 0.042545580809823694
        thickness: 0.019697959791376892
        pose: {x: -0.006971713516415734, y: 0.028199471783478425, yaw: -0.33309053284463097}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06642761815879013
        size_b: 0.04687104864135949
        thickness: 0.012926105665754483
        pose: {x: 0.10094528491947724, y: 0.021693430847947247, yaw: 0.9280161347315605}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04528048782302148
        size_b: 0.047836687232134724
        thickness: 0.010575039269122207
        pose: {x: -0.0218409335446364, y: 0.08737131310034939, yaw: 2.480633623177563}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05135375256288235
        size_b: 0.08053579389977222
        thickness: 0.015497381960704795
        pose: {x: -0.08113309123144719, y: -0.10226958527438446, yaw: 0.4796562782588798}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08387341473190073
        size_b: 0.0809449092389414
        thickness: 0.01720255000995476
        pose: {x: -0.08305484833702137, y: -0.015918152642926085, yaw: -1.7432785050394481}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08399947245399714
        size_b: 0.08542629999327697
        thickness: 0.010198573461892487
        pose: {x: 0.11525725749794223, y: -0.10356498727124366, yaw: -2.5645072044830344}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0707130944485132
        size_b: 0.04846605341501888
        thickness: 0.0169857984677219
        pose: {x: -0.003340224678517717, y: 0.03302743318072826, yaw: 0.40613212402249355}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.044061554862165286
        size_b: 0.07227598451020045
        thickness: 0.013855520095125598
        pose: {x: -0.01315529608794657, y: 0.103451958589314, yaw: 2.1871778052289246}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08557778706840496
        size_b: 0.09543224304759512
        thickness: 0.017049935817203245
        pose: {x: 0.08981028366300198, y: 0.024888164100786786, yaw: -0.9830756183890146}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06610972023978949
        size_b: 0.07114478563870458
        thickness: 0.01467857706096068
        pose: {x: 0.02932701760047257, y: -0.09493359254744851, yaw: -2.9127651301242583}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04078971060307402
        size_b: 0.09789474645317872
        thickness: 0.01986567684110849
        pose: {x: 0.1033631558120122, y: -0.0879912615294218, yaw: -2.7603158212391072}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06891488406849867
        size_b: 0.09880283623327224
        thickness: 0.01900221705058664
        pose: {x: 0.02108732001748923, y: -0.006399032580010643, yaw: -1.3441430623414057}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08235107436557693
        size_b: 0.041014183024145154
        thickness: 0.015659293710731735
        pose: {x: 0.039243091643461514, y: 0.04115053928165031, yaw: -0.3861802350472847}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09280894177167763
        size_b: 0.09967188883639784
        thickness: 0.01881017676679704
        pose: {x: 0.03416920538171567, y: -0.07990664092646321, yaw: 0.11320518325714923}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08530278023747664
        size_b: 0.0727615928565351
        thickness: 0.0108538967623244
        pose: {x: 0.12568884951307616, y: -0.042705422959773184, yaw: 2.3630677265182296}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04358811649812039
        size_b: 0.054855753459534085
        thickness: 0.010057180004277291
        pose: {x: -0.1467535528366646, y: 0.03101590431295359, yaw: 2.0212228531733585}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0957259344980162
        size_b: 0.0762252554257613
        thickness: 0.012648192925841023
        pose: {x: -0.04635730505521791, y: 0.028270817885962363, yaw: -0.9935416993406427}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05694301225164397
        size_b: 0.05146708410441505
        thickness: 0.01731480431946758
        pose: {x: -0.14914272683453716, y: 0.10295875760351297, yaw: 0.7732223390638158}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.057799185442782855
        size_b: 0.04914918270701814
        thickness: 0.01771491415777551
        pose: {x: 0.06585872334368804, y: 0.019698116164479584, yaw: 1.1342073758869553}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08613151780710751
        size_b: 0.09304085325697631
        thickness: 0.01982533763259116
        pose: {x: 0.05585635446597495, y: -0.06978282629105659, yaw: 0.27527946749492305}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040311078142331584
        size_b: 0.0545557258682952
        thickness: 0.013494825329155715
        pose: {x: 0.12315998101323991, y: -0.07463687010898463, yaw: -0.016447393406313182}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.052668652637181235
        size_b: 0.07166695676717924
        thickness: 0.019271964030104703
        pose: {x: 0.04464777252672137, y: 0.0005615129271681774, yaw: -0.47610479403598216}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08238897881637483
        size_b: 0.08376879622739618
        thickness: 0.01315768883381222
        pose: {x: -0.06267882197448307, y: 0.008582489072476135, yaw: 0.6844010805234846}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.054199808472813124
        size_b: 0.04824224590734154
        thickness: 0.016222464237874025
        pose: {x: -0.07533917656776248, y: 0.08758519675956636, yaw: 1.002803774054537}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04688721375172295
        size_b: 0.08973307845171366
        thickness: 0.014603443662796672
        pose: {x: -0.0451256902706412, y: -0.0054737833430787974, yaw: 2.5095301264823044}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0679128266726782
        size_b: 0.09521081257213908
        thickness: 0.015558663437192446
        pose: {x: 0.11747860853184536, y: 0.003291484511696725, yaw: -2.742667154121407}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06678597799570292
        size_b: 0.09659246804830413
        thickness: 0.013828327003592034
        pose: {x: -0.050111494183228675, y: 0.05153929838513549, yaw: -0.1323705679964644}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0635566390820656
        size_b: 0.08268678234245433
        thickness: 0.015354217958364471
        pose: {x: 0.007524210878448193, y: -0.008414967043488196, yaw: 0.5117533155967737}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0720568487024147
        size_b: 0.09707372596688024
        thickness: 0.013691485113658284
        pose: {x: -0.12282903092737596, y: 0.063932511300838, yaw: -1.8767226628287452}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05638257276682932
        size_b: 0.04908607640210012
        thickness: 0.016053542108353483
        pose: {x: -0.13678859422689876, y: -0.010326875258412915, yaw: 1.8357440895435184}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04930220543884541
        size_b: 0.06590935248762435
        thickness: 0.011326804650170141
        pose: {x: -0.045903774040336624, y: -0.02452838031656332, yaw: 1.5912453531088602}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06154788194480071
        size_b: 0.06391280016762424
        thickness: 0.017242834583766617
        pose: {x: -0.13352497820750314, y: -0.01754510270425723, yaw: -2.9405559955405374}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.077425824617606
        size_b: 0.053260632777648975
        thickness: 0.01243746263063266
        pose: {x: -0.13647748016221015, y: 0.08187861704958357, yaw: -2.267603364854048}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08251149869116683
        size_b: 0.09565546561915193
        thickness: 0.018797987545498593
        pose: {x: -0.1315084343575982, y: 0.05579483454433985, yaw: 2.827411337894964}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08038865034791041
        size_b: 0.050145948840216004
        thickness: 0.011912128631648186
        pose: {x: 0.033115802773416234, y: -0.05451960225690016, yaw: 1.146326621002581}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.044982717540596184
        size_b: 0.06687642538839476
        thickness: 0.013036499222581276
        pose: {x: -0.12446786762183613, y: -0.05793862722074761, yaw: 2.6004755977471667}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09733994713803357
        size_b: 0.04451428338344392
        thickness: 0.010863178240699238
        pose: {x: 0.07333516180267224, y: -0.04960121420167682, yaw: -2.2748086926317455}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07098973930908786
        size_b: 0.0581127966971971
        thickness: 0.011742293684794895
        pose: {x: -0.08552780022500274, y: 0.02684010534515825, yaw: 2.3232231077771806}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06269236384990545
        size_b: 0.04401025780157992
        thickness: 0.013810956530602762
        pose: {x: -0.07657671834038285, y: -0.037350400430433625, yaw: 1.3406841199219803}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06445155022502538
        size_b: 0.07426172027963664
        thickness: 0.01668982232974569
        pose: {x: 0.04764717342343635, y: 0.01130463172063374, yaw: 0.07270867654570834}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05905509834827788
        size_b: 0.045593185344672216
        thickness: 0.01489947374367433
        pose: {x: -0.06633417519083873, y: 0.08078918773233174, yaw: 0.6865389399856454}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08395506512543718
        size_b: 0.09034423844226822
        thickness: 0.01648488681420886
        pose: {x: -0.0889445534838516, y: -0.0033540835965518156, yaw: 2.747067012936263}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0787026471419986
        size_b: 0.06396899096798855
        thickness: 0.017619115940601154
        pose: {x: -0.12055299573077544, y: -0.08415048169559193, yaw: -2.7081368222343793}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09398335926035403
        size_b: 0.06444702718568451
        thickness: 0.013288847503329768
        pose: {x: -0.11928257186823689, y: 0.016755323766013623, yaw: -0.4227006164689002}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.060675291755794517
        size_b: 0.05249058067322615
        thickness: 0.019886936990703395
        pose: {x: 0.02032738136566481, y: -0.10483463200903789, yaw: -2.905219693143346}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07555451727875236
        size_b: 0.06454187853869653
        thickness: 0.0173933081830637
        pose: {x: -0.1280587720640461, y: -0.09379297280058874, yaw: -2.530130517504351}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0662135733733159
        size_b: 0.05675252657047079
        thickness: 0.01526177677181791
        pose: {x: -0.06503576564159302, y: -0.08612404020148778, yaw: -0.16165900390874244}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05777231886166071
        size_b: 0.06710544916007691
        thickness: 0.014007388300591513
        pose: {x: -0.14227877645542777, y: 0.047235650696138054, yaw: -0.49299786850613136}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07618395552499206
        size_b: 0.06277742250054097
        thickness: 0.019951503301635556
        pose: {x: 0.021528076174597982, y: -0.012883798985860256, yaw: -1.6450104596260249}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05787543504000281
        size_b: 0.04208126685128876
        thickness: 0.01731369783911852
        pose: {x: 0.04090743985304328, y: 0.05817018613172002, yaw: -0.08675187911813875}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06971324997151193
        size_b: 0.09450214092104996
        thickness: 0.010367675867002024
        pose: {x: 0.1328728915504404, y: -0.00449612919433892, yaw: -2.287339436246648}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.058899600184135543
        size_b: 0.06598115888457876
        thickness: 0.014611264748159835
        pose: {x: 0.12058253409693237, y: 0.03331894884108111, yaw: -2.862849567310629}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07241325696751198
        size_b: 0.06016924426766425
        thickness: 0.018797302069417807
        pose: {x: -0.04075093461233127, y: 0.10351171657424528, yaw: -1.960406639664631}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046915442905528626
        size_b: 0.05500262283061205
        thickness: 0.016872262791531506
        pose: {x: -0.03641467040209448, y: 0.03896866964971174, yaw: 1.4160596343373095}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08724583970661351
        size_b: 0.058180564981568615
        thickness: 0.01605177228949961
        pose: {x: 0.0643822939532779, y: -0.01078359453872426, yaw: -1.2627601803528394}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08870680987594787
        size_b: 0.05730948890827244
        thickness: 0.018542097712683205
        pose: {x: -0.01825695790649018, y: 0.006962462848449952, yaw: -0.4459119226431918}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05896551744067806
        size_b: 0.054715513618904615
        thickness: 0.011207324822562542
        pose: {x: -0.0017403201417896946, y: 0.09403613734900682, yaw: -2.6759883968453515}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06889380346316493
        size_b: 0.040117416050027076
        thickness: 0.010808422262496079
        pose: {x: -0.07332504334213752, y: 0.05212981307691522, yaw: -0.33671037262354186}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09922686215187036
        size_b: 0.09539663068204177
        thickness: 0.011569422528601906
        pose: {x: 0.048731246842766474, y: 0.04022120599481254, yaw: 0.0640407152917346}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040928541749738
        size_b: 0.054244597150115516
        thickness: 0.018235048622280765
        pose: {x: -0.05470691209611516, y: 0.11266788851315337, yaw: -2.092830799250108}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07080763572240543
        size_b: 0.0993660488177249
        thickness: 0.012156494531412206
        pose: {x: -0.0625505046239091, y: -0.08935963120985038, yaw: 0.524363366309792}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07051991112936956
        size_b: 0.08649099838757532
        thickness: 0.010274103648651254
        pose: {x: -0.04368466329841811, y: -0.016914898322701634, yaw: -0.06262701293393613}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09272881286947798
        size_b: 0.050100827968182375
        thickness: 0.0191637940301775
        pose: {x: 0.020858357304341362, y: -0.0792134394181043, yaw: 2.4060008360699836}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08865673547525113
        size_b: 0.07949455519181182
        thickness: 0.013965055300650835
        pose: {x: 0.10368657313754064, y: -0.048910090204950435, yaw: -1.3977922206805207}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.051472443149605834
        size_b: 0.04787250275995684
        thickness: 0.016470838843279087
        pose: {x: -0.05598980085819098, y: 0.005552338972779316, yaw: 2.582775907562427}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05180589060385839
        size_b: 0.0795683905067
        thickness: 0.019812254526324076
        pose: {x: -0.06377284764795112, y: -0.05443340121499371, yaw: -2.8789362366327955}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09337300436386867
        size_b: 0.09828807427674763
        thickness: 0.015126427110889441
        pose: {x: 0.1325092085340532, y: 0.0219402550921427, yaw: 2.6044804393888157}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.050014882145224884
        size_b: 0.0929435412676782
        thickness: 0.015533920333359624
        pose: {x: 0.011908368797398703, y: 0.112320367812261, yaw: -0.40163473022269525}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08538412802153539
        size_b: 0.09800296333186169
        thickness: 0.016641673976264593
        pose: {x: 0.010895695697889063, y: 0.04313369912858517, yaw: -1.413490187942793}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07012537122660022
        size_b: 0.08167084281883834
        thickness: 0.017706408406021133
        pose: {x: 0.0035007250326439133, y: 0.08594187265760317, yaw: -0.4602531458686592}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.062109343763371586
        size_b: 0.05048331536137987
        thickness: 0.01812075683691923
        pose: {x: -0.005718775325941894, y: -0.013979908524580031, yaw: -0.6350378368263123}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06770759324827076
        size_b: 0.09020656450313963
        thickness: 0.013080127256384761
        pose: {x: 0.1419356541695399, y: -0.007630943103173327, yaw: 0.05921508850757107}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08296689298946294
        size_b: 0.08722503985863116
        thickness: 0.016404141832395858
        pose: {x: -0.11472106224412267, y: -0.036671978821394224, yaw: 1.014549396999664}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06391087003382873
        size_b: 0.05714461873589187
        thickness: 0.012066017250684794
        pose: {x: -0.12925181025315668, y: 0.033739606306539174, yaw: 2.1023163513321954}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09876320654253007
        size_b: 0.07931842195180068
        thickness: 0.019056992010514584
        pose: {x: 0.05383997083292192, y: -0.04509745312458584, yaw: -0.18081054462625934}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05686495139706608
        size_b: 0.04959287038093879
        thickness: 0.010159490807393744
        pose: {x: 0.1327488610016875, y: -0.030369654096945545, yaw: -1.1738170452785956}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07978295112068376
        size_b: 0.04282266444096864
        thickness: 0.01917201545113133
        pose: {x: 0.04721205223331196, y: -0.032430503561780843, yaw: 2.0667715637666175}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04626658854329929
        size_b: 0.0549079418557252
        thickness: 0.01886895034603867
        pose: {x: 0.06300928200367766, y: 0.04841765418877167, yaw: 0.9147230078199575}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05213714120285957
        size_b: 0.06161680404848285
        thickness: 0.014533474215093024
        pose: {x: -0.15260666585089275, y: 0.016277894630505337, yaw: 2.3745786192648444}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09431179018576477
        size_b: 0.0612839705917465
        thickness: 0.0186178689898263
        pose: {x: -0.05230024044874982, y: -0.07606854803535018, yaw: 2.7796676110258813}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.054536862126465246
        size_b: 0.0689401047980731
        thickness: 0.013233166208448303
        pose: {x: -0.14828698538497215, y: -0.061862438767396555, yaw: -0.5783484719820722}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07060445196794282
        size_b: 0.05428343981953048
        thickness: 0.011407159275904154
        pose: {x: -0.02413789243023401, y: -0.02430451459212575, yaw: 1.1412747280121947}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05226016496621849
        size_b: 0.0970760259602225
        thickness: 0.018166218996249598
        pose: {x: -0.030176229673881498, y: 0.030248278490746714, yaw: -0.38418389157178323}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06758345114437696
        size_b: 0.047373857109680936
        thickness: 0.011692742864198118
        pose: {x: 0.05796174540248791, y: -0.020802028042627832, yaw: 2.828131459410998}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05126918549373981
        size_b: 0.08957293777003758
        thickness: 0.012743069254004232
        pose: {x: 0.014952044976619821, y: -0.00022520553748502092, yaw: 2.9232201869353505}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06445768897336478
        size_b: 0.07419315712214448
        thickness: 0.01389344306839338
        pose: {x: -0.010844223809949705, y: -0.1122852723299745, yaw: -2.027929558877838}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05169524157774369
        size_b: 0.07981755417676277
        thickness: 0.015354962255076769
        pose: {x: 0.07422355831307001, y: -0.11030959255644468, yaw: 0.12470306552557675}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04639328647028357
        size_b: 0.08945093319026769
        thickness: 0.016652685789208917
        pose: {x: 0.00569490026514239, y: 0.11681433463793368, yaw: -2.8423399466948647}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07125852842472405
        size_b: 0.04520634221113975
        thickness: 0.010145666556343622
        pose: {x: 0.0025029518963847197, y: 0.036960364005438395, yaw: -0.9320069061145526}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06148327501924269
        size_b: 0.06031353828206597
        thickness: 0.017937784194853403
        pose: {x: 0.13185253912421982, y: 0.023274190871334692, yaw: -1.9171886201156945}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.044909580535245325
        size_b: 0.0960779642271957
        thickness: 0.011411900446754268
        pose: {x: -0.13161002566701463, y: 0.008216820988493412, yaw: 2.0659348712846883}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08013265401562424
        size_b: 0.05721253439315749
        thickness: 0.018816809255536006
        pose: {x: -0.12310116979972621, y: 0.07485653253264932, yaw: -1.9103886086790132}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05285659529215292
        size_b: 0.06295983059989932
        thickness: 0.018280802513009113
        pose: {x: 0.009662619328094216, y: 0.002615413446204796, yaw: -1.9601125519989617}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08051101711347095
        size_b: 0.07919814883574557
        thickness: 0.011367925842453924
        pose: {x: 0.1335416617662424, y: -0.049816918844497154, yaw: -0.7434761261753113}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06451997638099367
        size_b: 0.08399224986671124
        thickness: 0.012057442704679032
        pose: {x: -0.08470254043168972, y: -0.022213526170114087, yaw: 2.718086253797499}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04272013697152371
        size_b: 0.08658779655366793
        thickness: 0.01782974274410288
        pose: {x: -0.07900153380648856, y: 0.06452571869250215, yaw: -1.9175107327981242}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04434079016857535
        size_b: 0.07041754568311212
        thickness: 0.01737772183810838
        pose: {x: -0.0731830771923482, y: 0.057048461582813764, yaw: -0.3999520522440063}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04811381033161597
        size_b: 0.058143029317334984
        thickness: 0.017789737041499554
        pose: {x: -0.1601937282234674, y: 0.04168260537981791, yaw: 0.3810404601943693}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04192356997831322
        size_b: 0.05213068471605729
        thickness: 0.015996945440402283
        pose: {x: -0.1454416115223268, y: 0.1135836483611578, yaw: -2.641138540323787}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06441314735297957
        size_b: 0.06649498480188781
        thickness: 0.013231088072811273
        pose: {x: -0.12207558186860122, y: 0.09009842681713477, yaw: -0.8061639218573742}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0927673958653979
        size_b: 0.062444617998886884
        thickness: 0.016378945957508176
        pose: {x: 0.016405771346812023, y: -0.025638869217315934, yaw: 0.6991491076188718}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05231789316035569
        size_b: 0.08063054890615755
        thickness: 0.019548661132975022
        pose: {x: -0.12879741281879278, y: -0.008397063691122697, yaw: 2.9374642350108093}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07106566793580396
        size_b: 0.04733658970603154
        thickness: 0.0156599788234409
        pose: {x: -0.12983664222906238, y: 0.001698551639651713, yaw: 0.25058954898885544}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07749333277831728
        size_b: 0.05783315931546573
        thickness: 0.01431835763255888
        pose: {x: -0.12205829047650181, y: 0.08085005784747037, yaw: 0.1734163976802332}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06088508563437116
        size_b: 0.08058117526563392
        thickness: 0.010277286338702401
        pose: {x: -0.0032891622783493696, y: -0.00226713692369209, yaw: -2.005369318382619}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.054615678364534945
        size_b: 0.050737320682327725
        thickness: 0.011362948090127242
        pose: {x: -0.12190807967174502, y: -0.10597981767803427, yaw: -2.1860506821848382}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05287689493383357
        size_b: 0.055353540803861324
        thickness: 0.012350158941442575
        pose: {x: -0.11027815364250017, y: 0.03877403923672794, yaw: -1.1729945267150634}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09795100371057858
        size_b: 0.0653996742793527
        thickness: 0.010887940917889912
        pose: {x: -0.024002199519586674, y: -0.09271856170744959, yaw: -0.01052845057446783}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06427101419985515
        size_b: 0.08775483377170298
        thickness: 0.01775155196072524
        pose: {x: 0.13047465977216804, y: 0.04222344531697569, yaw: 0.0005457048670356457}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052443355862934506
        size_b: 0.09949082450329177
        thickness: 0.013507448005334047
        pose: {x: -0.05013576968601519, y: 0.1097609258656648, yaw: -0.6115490016775618}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04961266907065205
        size_b: 0.07877314921900111
        thickness: 0.019289036003375185
        pose: {x: -0.058628735763251116, y: 0.03720900323333534, yaw: -2.300460572582395}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09896831633382408
        size_b: 0.08032480392232871
        thickness: 0.01544400203143394
        pose: {x: 0.028572093125126954, y: 0.023051427791505992, yaw: 1.7665691683074378}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06418505506356945
        size_b: 0.04068955695867237
        thickness: 0.011971121123241616
        pose: {x: -0.05209157600884666, y: 0.10724766624251778, yaw: 0.5743178580318342}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08533069104059574
        size_b: 0.04824254558182704
        thickness: 0.01462754453119123
        pose: {x: -0.06933489171096954, y: 0.02770872681093106, yaw: -2.3502018010695256}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08975875748380599
        size_b: 0.094880794956365
        thickness: 0.016514404737796615
        pose: {x: -0.10293095244419312, y: 0.07316448203325807, yaw: 1.387803076656434}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05912480956636747
        size_b: 0.09502084018160609
        thickness: 0.013004200036556788
        pose: {x: -0.08672205044656049, y: -0.0016594219351480921, yaw: -0.15299916795857538}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06424329788437624
        size_b: 0.04454135843298421
        thickness: 0.017469633958944998
        pose: {x: 0.015020187732652825, y: 0.0108547145075782, yaw: 1.385014302538666}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09594307290956183
        size_b: 0.04705035463970794
        thickness: 0.01738810374794477
        pose: {x: 0.061272485902041415, y: 0.05436859171645672, yaw: -0.6892358699354135}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0670772931570113
        size_b: 0.05695389065282998
        thickness: 0.010709192673590048
        pose: {x: 0.11522917560196662, y: -0.06125575183216256, yaw: -1.4801770114560586}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07875953375475268
        size_b: 0.07175047986013877
        thickness: 0.013804046071583746
        pose: {x: 0.045078039023027844, y: -0.05600781206117206, yaw: 2.4245157980964622}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08181473761520265
        size_b: 0.04654978936504624
        thickness: 0.01603344231470353
        pose: {x: 0.11166660079802582, y: -0.03313786450127348, yaw: 0.8527307343576624}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05521168738550414
        size_b: 0.09905581098359753
        thickness: 0.017839472220066675
        pose: {x: 0.04000379805422008, y: -0.03151099375086078, yaw: 2.94950684125316}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07533215949958645
        size_b: 0.0985018322210344
        thickness: 0.015578493459978845
        pose: {x: 0.038711666556409764, y: 0.057297523949887616, yaw: -0.7067210479114006}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05800229743102585
        size_b: 0.04400029021680315
        thickness: 0.017139710181036383
        pose: {x: 0.07838465054341018, y: -0.027544534545960078, yaw: 0.1471480241337586}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06719209866667791
        size_b: 0.04622041317490638
        thickness: 0.013543449604767863
        pose: {x: 0.1493886364922191, y: -0.030530738998596325, yaw: 1.9328884029705682}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07524518480175775
        size_b: 0.08463655589484011
        thickness: 0.016110820606596656
        pose: {x: 0.06925190756750967, y: 0.09029769988137004, yaw: -0.011220943174535147}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04263074974300932
        size_b: 0.06688773388110075
        thickness: 0.014519797371611742
        pose: {x: 0.07199253673906594, y: 0.053250964551923685, yaw: 1.5020392199317012}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0532833291525131
        size_b: 0.0544739785336461
        thickness: 0.010810501683530262
        pose: {x: 0.04510985581264482, y: 0.10634569618098892, yaw: -1.965591071446218}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0514255080719523
        size_b: 0.08563273716884823
        thickness: 0.018085675766853992
        pose: {x: 0.13217218581557394, y: 0.05736540950333298, yaw: -1.882358749080759}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05072155767208422
        size_b: 0.04783155870195616
        thickness: 0.013283790219062369
        pose: {x: 0.06692460493411359, y: -0.09114953313819882, yaw: -2.1946472521170555}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09291448088723309
        size_b: 0.07230324739322987
        thickness: 0.01084372051935658
        pose: {x: 0.07107172922067087, y: -0.00608792686308042, yaw: -0.5937899811254792}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.059871858972983305
        size_b: 0.07251286767453968
        thickness: 0.017444382859809822
        pose: {x: 0.14691189332528926, y: -0.08979015884129056, yaw: -2.5994092521442047}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05876050144312711
        size_b: 0.040299386661734875
        thickness: 0.01565662223610416
        pose: {x: -0.10134330014459227, y: -0.03058412540002156, yaw: -1.6181556483447745}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07180831714811997
        size_b: 0.06679785597873579
        thickness: 0.019806085097426516
        pose: {x: -0.08673230693125455, y: -0.0998115665020182, yaw: -3.01518838278629}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.040046254046143474
        size_b: 0.06321584720024807
        thickness: 0.01671860011100383
        pose: {x: -0.0051493289051463, y: -0.09616552182941195, yaw: -1.3686335920197588}
        target: false
        density: 700.0
