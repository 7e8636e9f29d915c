suite: n9
version: 1
seed: 3009
generator: "make_suites v1: random_scene(n_objects=9, n_targets=3, shapes=novel+default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04404349099999858
        size_b: 0.07305884335179053
        thickness: 0.015105103321245813
        pose: {x: -0.10199406095277884, y: -0.0770674244889486, yaw: 2.700663084280296}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.048652119746840077
        size_b: 0.09343470122806245
        thickness: 0.011351397171421512
        pose: {x: 0.15295725480211744, y: -0.03531728500770631, yaw: 2.4912379180365782}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06109252189013933
        size_b: 0.0465474300764361
        thickness: 0.016796637858362676
        pose: {x: -0.08319421978147629, y: 0.027057658221427056, yaw: -2.544810041151754}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09601767822493451
        size_b: 0.09806210080009256
        thickness: 0.011520557762742595
        pose: {x: 0.0835084262545849, y: -0.08878349460958984, yaw: -0.048536592351204444}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07121309422030062
        size_b: 0.04091091785706524
        thickness: 0.012801471059438317
        pose: {x: 0.05072809192477021, y: 0.06013915921607463, yaw: -2.187313462637185}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.049300859036837674
        size_b: 0.05898218818692859
        thickness: 0.010950296605182033
        pose: {x: 0.14906518468663124, y: 0.04772718742080484, yaw: 1.64148066178661}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05310015540427497
        size_b: 0.04569465972232588
        thickness: 0.01400681283540232
        pose: {x: -0.03567389615662017, y: -0.013375463516159702, yaw: 1.7997514579300002}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04087801688252939
        size_b: 0.044925111143612265
        thickness: 0.019638336038852768
        pose: {x: 0.021640416242659916, y: -0.02334401179156541, yaw: 1.1164685125876534}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04503184044066952
        size_b: 0.06429433294121001
        thickness: 0.0190250770080115
        pose: {x: -0.13505454074194834, y: 0.027729650676800638, yaw: -0.21843146624985366}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04292969967312217
        size_b: 0.06152447746271536
        thickness: 0.01121945923020039
        pose: {x: 0.15380117941191404, y: 0.07974558658576705, yaw: 0.8591697602413673}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08258056757410479
        size_b: 0.05417898654343331
        thickness: 0.011566128438801962
        pose: {x: -0.10900601551947221, y: -0.09491470017554499, yaw: 1.987275337821231}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07747645664534805
        size_b: 0.09199243972816318
        thickness: 0.017488509457267883
        pose: {x: 0.10132418204942281, y: 0.07044973649253969, yaw: 0.0350841519150884}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05079036624420174
        size_b: 0.05632511057985569
        thickness: 0.016836834382793764
        pose: {x: -0.0006891449716958098, y: 0.00989533724523578, yaw: -2.6002094534759386}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08892568616028326
        size_b: 0.04392416787867411
        thickness: 0.0199550941511736
        pose: {x: -0.02834069639331191, y: -0.04193560531705781, yaw: 2.542182612468931}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09583446191798266
        size_b: 0.0533486519433985
        thickness: 0.013966136801466418
        pose: {x: 0.10238846372655655, y: -0.03889778172295366, yaw: 2.694523380922199}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.0908650315000247
        size_b: 0.07439979863297141
        thickness: 0.0151553157622111
        pose: {x: -0.06880387093474648, y: 0.052504894244710915, yaw: -1.2115437176231671}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05584240280535668
        size_b: 0.05927964152477452
        thickness: 0.016391022609001132
        pose: {x: -0.14580679476844433, y: 0.04545937379156692, yaw: -2.6480347611653716}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05022253388802854
        size_b: 0.06650764044513072
        thickness: 0.014628052876452701
        pose: {x: 0.05996674526979537, y: -0.09265807239477544, yaw: 1.5310674956660622}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09855784339881206
        size_b: 0.07244537088070581
        thickness: 0.01952169372768644
        pose: {x: -0.0390319259691336, y: -0.010442974428487295, yaw: 0.7756472937187424}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05999988266621385
        size_b: 0.04412586496696675
        thickness: 0.014898325104759988
        pose: {x: 0.022445745900926822, y: 0.07030579156373576, yaw: -1.166663820213035}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04506974800023101
        size_b: 0.04409852359640853
        thickness: 0.01762201932910716
        pose: {x: 0.09386042959927973, y: 0.06059849029769113, yaw: -0.8557430241733965}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04373821672087276
        size_b: 0.0829338782063872
        thickness: 0.01975522974267865
        pose: {x: -0.08935600522449579, y: -0.06478917775336415, yaw: -1.9507372123742341}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.0668730117710288
        size_b: 0.052595991842580445
        thickness: 0.014922845707656979
        pose: {x: 0.1282019851327347, y: -0.10579301708942282, yaw: -1.6452097073400036}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04797149216691828
        size_b: 0.07622375138209009
        thickness: 0.019680178642702523
        pose: {x: -0.14732212087061203, y: -0.05446598248187004, yaw: 1.0147748452518606}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04919205982367474
        size_b: 0.04386509630033443
        thickness: 0.01971593045382964
        pose: {x: -0.03624763614459267, y: -0.09266675826743787, yaw: -3.1169521144489405}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09606185430790715
        size_b: 0.0643951777252288
        thickness: 0.01777928295072545
        pose: {x: 0.07433192090873061, y: -0.03928777892652355, yaw: 0.5068031076976358}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.049003294701225816
        size_b: 0.04018202716129873
        thickness: 0.016294595501439156
        pose: {x: -0.1424966895340322, y: 0.03015085828238956, yaw: -0.9759969704394451}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.08606219282716618
        size_b: 0.07890384447283993
        thickness: 0.016394513708692403
        pose: {x: -0.11797952369933451, y: -0.06920726285174292, yaw: -0.8363916277633234}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.043045291192243006
        size_b: 0.09496779962294015
        thickness: 0.010155458071091196
        pose: {x: -0.03494485650635068, y: -0.1094367497013382, yaw: -0.6143401532124115}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05482444521544595
        size_b: 0.052069926248087615
        thickness: 0.018917230642185656
        pose: {x: 0.011048490251104992, y: 0.11161818277071867, yaw: 1.7444557974347275}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07907590249182322
        size_b: 0.05262062398381012
        thickness: 0.016554675824761892
        pose: {x: -0.1400859748974781, y: 0.012477887087212813, yaw: 2.6996720785241637}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09751767024338955
        size_b: 0.0733769221984659
        thickness: 0.010648916351885598
        pose: {x: 0.11680721382994816, y: 0.044850329130299904, yaw: -2.8939962287407552}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041169286570202586
        size_b: 0.07499110601772838
        thickness: 0.01854444432495727
        pose: {x: 0.01393380976421732, y: -0.07309404663246998, yaw: -2.3085514031922463}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06081603413187876
        size_b: 0.06062583796044321
        thickness: 0.017569654267258077
        pose: {x: 0.09196301230271778, y: -0.08106172240536418, yaw: 0.5147239162768789}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04870529262651244
        size_b: 0.09167033198676745
        thickness: 0.01817961688990221
        pose: {x: -0.11447404009648217, y: 0.0767372790221339, yaw: 2.0319803916913823}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07923724437171956
        size_b: 0.08461117485863387
        thickness: 0.01458558297330612
        pose: {x: -0.05497327358206916, y: 0.012904849817473057, yaw: 0.5051660523219503}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08488669133806256
        size_b: 0.04473604285015662
        thickness: 0.011678442884597772
        pose: {x: -0.012574294665032348, y: -0.06991086554978407, yaw: 2.885210591335527}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05565213643846427
        size_b: 0.07589493624254282
        thickness: 0.019976808603609994
        pose: {x: -0.036537707579848505, y: 0.013039980443165428, yaw: -1.8296673127914196}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07978880462263171
        size_b: 0.09780636007695026
        thickness: 0.011433454987693732
        pose: {x: 0.12475320591528913, y: 0.06023615321637188, yaw: 1.073919675868237}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04019189129856145
        size_b: 0.053916232961421645
        thickness: 0.01749103907705301
        pose: {x: 0.033364710414922644, y: 0.06425114297827042, yaw: 2.450087985235708}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08140343142628541
        size_b: 0.08235780311712984
        thickness: 0.018596376876594736
        pose: {x: 0.07060471552382205, y: -0.024840345535287314, yaw: -0.5910403291979778}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04340334346419472
        size_b: 0.06517106065405415
        thickness: 0.016537899713601617
        pose: {x: -0.06919130532966601, y: 0.07984731351047206, yaw: -0.6709618896285092}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.059416691600829685
        size_b: 0.044233350280191056
        thickness: 0.01521913670210737
        pose: {x: 0.12706759100259005, y: -0.08747196265310508, yaw: -0.08468937250915687}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06218666891829448
        size_b: 0.05619591888831216
        thickness: 0.017259575542782776
        pose: {x: -0.10790352725460013, y: -0.03949389576977207, yaw: -0.2752342842627571}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05037127128052972
        size_b: 0.08209541280162858
        thickness: 0.015580971157513829
        pose: {x: 0.05846923623802405, y: -0.0985767298961751, yaw: 1.4028749163765681}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04084576599758609
        size_b: 0.08978614741787373
        thickness: 0.012625698923478451
        pose: {x: 0.11549876922252597, y: -0.05087344949365166, yaw: 1.4981727401615688}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08310825379233987
        size_b: 0.07552644692037877
        thickness: 0.011139878926315478
        pose: {x: -0.13805742262299248, y: -0.044050712459545546, yaw: -2.990781259554206}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04236159721695581
        size_b: 0.09878873261854991
        thickness: 0.01592903964233043
        pose: {x: -0.017010062988434632, y: 0.07469642331985654, yaw: 1.3874528988207944}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.061274963234890706
        size_b: 0.04174994334478741
        thickness: 0.017368103416678087
        pose: {x: -0.06562558622764154, y: -0.028273221294530915, yaw: 2.2282252774776605}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05745837536719319
        size_b: 0.040371133345783135
        thickness: 0.011406688336197797
        pose: {x: -0.031183375617471337, y: -0.07264344003444723, yaw: -0.6420382560723725}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04304681892300248
        size_b: 0.06154909113373024
        thickness: 0.015925813108248456
        pose: {x: 0.06447658448321708, y: -0.04138115682657621, yaw: 1.0966738876466158}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06843267236521096
        size_b: 0.07786560822400725
        thickness: 0.01890045914660703
        pose: {x: 0.07967563940242481, y: 0.05914641537334389, yaw: 2.1552196717958623}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.054042217763733316
        size_b: 0.09452424921540734
        thickness: 0.011123006078241314
        pose: {x: 0.14691244753274416, y: -0.003450459636103992, yaw: 2.2109393693571944}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04102893599623126
        size_b: 0.07319610080741909
        thickness: 0.010978426235861195
        pose: {x: -0.13420607015653435, y: 0.05418345372462721, yaw: 1.9277263056842324}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.042149124261221485
        size_b: 0.05615063652147499
        thickness: 0.014341972229232124
        pose: {x: 0.09036921544519813, y: 0.03098498151893478, yaw: 2.393204907668327}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09215942025294685
        size_b: 0.06883204267236954
        thickness: 0.011238908058681713
        pose: {x: 0.025455484382441107, y: -0.09210846949289002, yaw: -2.844923472420833}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054701747882174356
        size_b: 0.09537827185516512
        thickness: 0.0124372077393109
        pose: {x: -0.08220021806828139, y: 0.0742913982522228, yaw: -2.1224188450139554}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05506298953612473
        size_b: 0.0996095274605552
        thickness: 0.016709910985133605
        pose: {x: -0.14365687685289702, y: 0.10157984799961339, yaw: 2.980390627346644}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05426935064191517
        size_b: 0.07435452029481629
        thickness: 0.012175833900681145
        pose: {x: 0.01199707963259361, y: -0.028963324897385984, yaw: 0.011478185707145094}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08374901498644913
        size_b: 0.04682858113153375
        thickness: 0.016413443567042635
        pose: {x: -0.05224847900781929, y: 0.002915817103575191, yaw: 0.942731770505806}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07117046123914343
        size_b: 0.09406652404792985
        thickness: 0.015536730495834906
        pose: {x: 0.018301647370264712, y: 0.10205035925248443, yaw: 1.3805942185430151}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04345069858752762
        size_b: 0.06558859383692907
        thickness: 0.017117125550582212
        pose: {x: -0.12906195501427958, y: -0.042341544139451695, yaw: 0.9310544417540711}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09917585832778289
        size_b: 0.049749207860204495
        thickness: 0.017473423951437257
        pose: {x: 0.13495220521991844, y: -0.028192791471925507, yaw: 1.7222701829207665}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07714075816753281
        size_b: 0.08395643716331216
        thickness: 0.01168826523189779
        pose: {x: 0.056963802201340036, y: 0.09250204534986811, yaw: -0.3528587250042632}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06417748434639961
        size_b: 0.04806343617761708
        thickness: 0.013069409477525802
        pose: {x: -0.09331276926395371, y: -0.032250000671563736, yaw: 0.02843615502934904}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07421907714118131
        size_b: 0.09304340522356479
        thickness: 0.01263496489579186
        pose: {x: -0.14118687983100503, y: -0.09592108730155682, yaw: 0.9175641847207139}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0787921657050426
        size_b: 0.0736420183908966
        thickness: 0.012777043875541055
        pose: {x: 0.028890153493409287, y: 0.01786105087135073, yaw: -1.119833469370818}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08728015500493205
        size_b: 0.08943369973678658
        thickness: 0.017590007961275606
        pose: {x: 0.12312230588608034, y: 0.019973490011681916, yaw: 2.10215088910355}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0975839157707582
        size_b: 0.04416895743626658
        thickness: 0.01844195574599077
        pose: {x: 0.15381463973216672, y: -0.04375264430834727, yaw: -0.7581808720378991}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09814098125000156
        size_b: 0.06123617599198954
        thickness: 0.014011112427306478
        pose: {x: -0.08189267569907242, y: 0.05481443250386872, yaw: -2.5412814793126497}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05885613401753507
        size_b: 0.0582439555004204
        thickness: 0.016539063653247327
        pose: {x: 0.0480218554043004, y: -0.07364076016736083, yaw: 2.8427992128141275}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05623665315308305
        size_b: 0.065310860416062
        thickness: 0.018747610821536934
        pose: {x: -0.13032450449781935, y: 0.10072435667527388, yaw: -1.5786153303097998}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.07882515562034034
        size_b: 0.09321944700786303
        thickness: 0.013336781594268305
        pose: {x: 0.07489774232706922, y: -0.017258195774102675, yaw: -0.4757347158893528}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.043667366343990224
        size_b: 0.06521358444621564
        thickness: 0.013540308426423679
        pose: {x: -0.03757502582717681, y: -0.10780785682162863, yaw: -1.6782822870894558}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05509381606566652
        size_b: 0.05161255306612326
        thickness: 0.014662402477745905
        pose: {x: 0.14945633613079354, y: -0.09397267146364058, yaw: 0.5765575247017014}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04945070810213625
        size_b: 0.09366576785986949
        thickness: 0.019024372135117755
        pose: {x: -0.14239050386682314, y: -0.10877396732427572, yaw: -0.7081437191040987}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05959416550009375
        size_b: 0.06163945061996119
        thickness: 0.013087913560731072
        pose: {x: 0.07129842892981794, y: -0.10610671246448769, yaw: -1.413611536163085}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08227235072312536
        size_b: 0.04225011372135059
        thickness: 0.013809635294273339
        pose: {x: 0.020631886230841945, y: 0.08421296745590512, yaw: -1.415938494891869}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07538179367760643
        size_b: 0.08782491644725013
        thickness: 0.010672415566501049
        pose: {x: -0.0997147948609217, y: -0.017025596313389693, yaw: -0.07061766212977982}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.09220107112385818
        size_b: 0.06763672263071914
        thickness: 0.019819151530035953
        pose: {x: -0.12510699582006685, y: 0.08823317004762665, yaw: 0.005216619440713277}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06201892470497187
        size_b: 0.05908320929260484
        thickness: 0.01431177246679984
        pose: {x: 0.1176098813476846, y: 0.09540593010908399, yaw: -2.461965250699663}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.05441825346244249
        size_b: 0.06519199846088682
        thickness: 0.010427824226049645
        pose: {x: 0.11296273539449478, y: 0.0934913203305687, yaw: -1.6142369593547663}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05007042237263104
        size_b: 0.08062486489207588
        thickness: 0.014148970375666085
        pose: {x: -0.09800687868232148, y: -0.1008655258499862, yaw: 0.5768710867059124}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07208628111697069
        size_b: 0.06250403371692442
        thickness: 0.01745352883790181
        pose: {x: 0.09237923619359958, y: -0.00905633212472104, yaw: 0.3684052685540622}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06246118713397619
        size_b: 0.0946033345068968
        thickness: 0.014063445933403388
        pose: {x: -0.0323236179388349, y: 0.06491164320726972, yaw: 0.14581404856187952}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.057463313528896796
        size_b: 0.09305547897345354
        thickness: 0.010827957899945739
        pose: {x: -0.04188461596612156, y: -0.058844908637433385, yaw: -0.7113531843122121}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06967730474037287
        size_b: 0.05919905289117507
        thickness: 0.012130114080702407
        pose: {x: 0.055380283588338186, y: -0.10035013844603663, yaw: 2.469651955479587}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06786197574670874
        size_b: 0.044925961098842
        thickness: 0.01815287223847633
        pose: {x: 0.04476835169792254, y: 0.09066408969663817, yaw: -0.31486255888673}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04327114420716726
        size_b: 0.042015792547604264
        thickness: 0.014602700024439471
        pose: {x: 0.1267161594771639, y: -0.05844939777628644, yaw: -0.6041314198405128}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07783283190687248
        size_b: 0.09990736921325323
        thickness: 0.019846510246901247
        pose: {x: -0.11863041050236434, y: 0.00025851451085212585, yaw: -0.7224444395918455}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04789442335045829
        size_b: 0.08857498383736627
        thickness: 0.01859464415857074
        pose: {x: -0.04733164820937308, y: -0.11569199687613427, yaw: 2.090346566860874}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05448834825788969
        size_b: 0.05719642877193853
        thickness: 0.01951811596508667
        pose: {x: 0.024795413991282073, y: -0.007367459709743951, yaw: -2.3452221540148908}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08921895373267649
        size_b: 0.05450445514330083
        thickness: 0.01752886406319588
        pose: {x: -0.1267591384671935, y: 0.06317497601222358, yaw: 0.858488212724108}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.061171962709008404
        size_b: 0.04032286429384613
        thickness: 0.014356052294455843
        pose: {x: 0.14118182004853405, y: -0.07484677650530541, yaw: 1.7532033666356197}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.078188080024143
        size_b: 0.09802598695083398
        thickness: 0.015304452585801022
        pose: {x: -0.03257157050114767, y: 0.05946966451200589, yaw: -1.169273468901648}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04958277677883996
        size_b: 0.07934650585865788
        thickness: 0.010001857957677362
        pose: {x: -0.06139611226291515, y: -0.025681687257653102, yaw: 1.8278196429883948}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.045413408435753394
        size_b: 0.06866206228820625
        thickness: 0.019604823241143654
        pose: {x: 0.09584561859666066, y: -0.05291138755122432, yaw: -0.9128749952130009}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05188786816405277
        size_b: 0.05303601821505246
        thickness: 0.015645164724382373
        pose: {x: -0.14697333495590598, y: -0.11814158690837673, yaw: -2.3618529778446176}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07448674917459769
        size_b: 0.04628700435808908
        thickness: 0.01739535584881931
        pose: {x: 0.10788997385910601, y: 0.06285327432899965, yaw: -1.72778678574729}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.05868627930209244
        size_b: 0.09518988671865153
        thickness: 0.012366826869758079
        pose: {x: 0.09001946356749388, y: 0.10097937987042271, yaw: -0.026998057393037733}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05122759044582735
        size_b: 0.09777054900303393
        thickness: 0.01672491270975185
        pose: {x: 0.136412431527597, y: -0.09034314939854823, yaw: 0.7664675046384719}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09042308280217042
        size_b: 0.0995329660644644
        thickness: 0.010856410963552481
        pose: {x: 0.049655533725757206, y: -0.023608293887824802, yaw: -1.339030197199706}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09038761698622211
        size_b: 0.0857022711269852
        thickness: 0.015495802271176317
        pose: {x: -0.1266802285163224, y: 0.09894801334395692, yaw: -1.0466684265839543}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06946304077751388
        size_b: 0.044464778802852566
        thickness: 0.01996790120818426
        pose: {x: -0.05503277240260537, y: -0.04962101423877292, yaw: -0.8245213496419819}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07728390195722598
        size_b: 0.0972845441048107
        thickness: 0.010423183785867443
        pose: {x: 0.0020129281239260333, y: 0.08583364053310166, yaw: -1.819063567629641}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05125157652487938
        size_b: 0.05379423718315513
        thickness: 0.012678949335012624
        pose: {x: -0.14142053414229283, y: -0.09946265450425532, yaw: 1.8852332567935042}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.043803186804938984
        size_b: 0.0512668379087145
        thickness: 0.01700435481244933
        pose: {x: 0.14659495554792037, y: 0.1050037180725342, yaw: 0.7434001651483118}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06850667468833219
        size_b: 0.0600986014288862
        thickness: 0.01831341258182366
        pose: {x: 0.12371672957060845, y: 0.015377178171769229, yaw: 2.905599055053859}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05633923646497657
        size_b: 0.08402483227281524
        thickness: 0.01741096614319257
        pose: {x: -0.15659445433636487, y: -0.010940698092134077, yaw: -1.5668500680914854}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07720104897083863
        size_b: 0.09444915583176355
        thickness: 0.012721980146843937
        pose: {x: 0.026847314872554623, y: -0.09568790117242151, yaw: -0.5016367676029136}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06110599956701244
        size_b: 0.0761019527480563
        thickness: 0.012289360864702914
        pose: {x: 0.1097148011080776, y: -0.003594053777378009, yaw: -2.9929105085286647}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.040311823475057296
        size_b: 0.09926721113401915
        thickness: 0.015315503145854831
        pose: {x: 0.0028895363969059507, y: 0.08456783763485112, yaw: 0.4125263985662291}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04402589922287744
        size_b: 0.04224979994356243
        thickness: 0.017153830502510202
        pose: {x: -0.12452547683314319, y: 0.04071582483672603, yaw: -1.9190083374292053}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08306238793961816
        size_b: 0.05177597669427512
        thickness: 0.013676374733328006
        pose: {x: -0.12048568542270365, y: -0.08401407916841343, yaw: -0.318770051557534}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06823955529682851
        size_b: 0.07111445542886749
        thickness: 0.010785740142782597
        pose: {x: -0.031163178678988435, y: -0.009873390972719026, yaw: -2.1252249670725774}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.05779421802104574
        size_b: 0.06458767539164222
        thickness: 0.016029251213274615
        pose: {x: -0.08877186291896776, y: 0.09744587615513967, yaw: -3.0843698586652204}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.043017611671489334
        size_b: 0.061887826478363064
        thickness: 0.015624167539599547
        pose: {x: 0.0966731295947342, y: 0.046489693011396216, yaw: -1.3757037777586159}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.04081937482160725
        size_b: 0.06616598096171747
        thickness: 0.018853433285502624
        pose: {x: -0.023798906151922927, y: 0.031698954704515336, yaw: -1.9875994539056283}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07055915956210822
        size_b: 0.07436038771642325
        thickness: 0.018661369393591257
        pose: {x: -0.0040925838986870244, y: 0.09725638657479899, yaw: -2.235925740151082}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08755775803104848
        size_b: 0.08615654078517362
        thickness: 0.010950469910863772
        pose: {x: -0.09064343899250274, y: 0.029492725307304846, yaw: -2.4191749737381794}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04137153691015238
        size_b: 0.04568577009872601
        thickness: 0.010758492274649797
        pose: {x: 0.10875725707851117, y: 0.07380126546893837, yaw: 1.3139024880955965}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052181890232156816
        size_b: 0.08543571246368378
        thickness: 0.01722719672024701
        pose: {x: 0.06096872075916862, y: 0.09794278752925373, yaw: 0.7947804512371683}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08198899025124848
        size_b: 0.051419075418749675
        thickness: 0.011344925726030321
        pose: {x: -0.003262769002451038, y: -0.01764652291039237, yaw: 0.5781844141028376}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08810399325240509
        size_b: 0.05368678802364917
        thickness: 0.019698111642294805
        pose: {x: -0.038600791161764514, y: -0.1008349416665599, yaw: 2.7213577024449487}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.0634052398974395
        size_b: 0.054392874545181234
        thickness: 0.014903629465177693
        pose: {x: -0.12535828276852604, y: 0.09156614053128734, yaw: 2.6219635128605683}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.054912212158042144
        size_b: 0.05337268346634742
        thickness: 0.012668808650715221
        pose: {x: 0.11532644747343088, y: -0.07975828032807614, yaw: -1.658359260000153}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.062144237466608035
        size_b: 0.04328216193260769
        thickness: 0.017471985455746842
        pose: {x: 0.03983130499959536, y: -0.04509917331543299, yaw: -2.494403474807548}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09739129465550919
        size_b: 0.054970754051552786
        thickness: 0.0175264477968394
        pose: {x: -0.040563216844383215, y: -0.054708193402070365, yaw: 0.091774033495438}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05526363445075749
        size_b: 0.09325423761504498
        thickness: 0.011583532959039623
        pose: {x: 0.013391878339162472, y: 0.023266961948805537, yaw: 0.5999594890025954}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06819917426571977
        size_b: 0.09935347694112495
        thickness: 0.013881355837054663
        pose: {x: 0.021522739442693062, y: 0.07385107628950854, yaw: -2.427807986085472}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08351203371424318
        size_b: 0.0995618564524701
        thickness: 0.015668213020785027
        pose: {x: -0.04620448253568954, y: 0.040133606633523305, yaw: -0.3593544551657719}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06831906399187869
        size_b: 0.0862646488609769
        thickness: 0.016232797121571087
        pose: {x: -0.10901524654019099, y: -0.008931140383294567, yaw: -1.2723168941642642}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04701373104066682
        size_b: 0.08486536661647426
        thickness: 0.013459726845721389
        pose: {x: 0.114617552907508, y: -0.04509810436359174, yaw: -1.0633240483187643}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08150129223953173
        size_b: 0.09669737144967981
        thickness: 0.015308473840185608
        pose: {x: 0.12659067688421657, y: 0.024930132928526666, yaw: 2.2792049716968252}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06788605636855505
        size_b: 0.05403200407929361
        thickness: 0.014056156666580978
        pose: {x: -0.142513426863683, y: 0.061745198004371116, yaw: 0.23712124119979983}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.048427026190346625
        size_b: 0.04779684519539556
        thickness: 0.015645099728924493
        pose: {x: 0.02442363306884543, y: 0.11597537326724056, yaw: -1.216603382995599}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04468222912831512
        size_b: 0.08809967796786985
        thickness: 0.012015847867671412
        pose: {x: -0.10045181896129647, y: -0.053333019805906545, yaw: -0.8591763215226944}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05413604026823345
        size_b: 0.04837344858334084
        thickness: 0.018346461941978233
        pose: {x: 0.11198362513947155, y: -0.07698068151643347, yaw: -1.614468102854331}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05674678954127667
        size_b: 0.05278327933156363
        thickness: 0.018254918343470095
        pose: {x: -0.0296074837872137, y: -0.028475781267502553, yaw: 1.636663722429403}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05534871991640953
        size_b: 0.06535529888429148
        thickness: 0.017309097100179575
        pose: {x: 0.02098676953662143, y: -0.06917340453771618, yaw: -1.6850315011602481}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.0677244213047343
        size_b: 0.07634596986433143
        thickness: 0.012085903991123201
        pose: {x: 0.13119080774533823, y: 0.008052106226674793, yaw: -2.6373588627500766}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.056634308914308026
        size_b: 0.09996679611948278
        thickness: 0.019439788523828667
        pose: {x: -0.08421220320518318, y: 0.08934630688734882, yaw: -2.2624182161820676}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05650867944873987
        size_b: 0.05857257420655447
        thickness: 0.015135172399800032
        pose: {x: -0.11687572641154753, y: 0.02930083242573983, yaw: -1.026904871089155}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05917192338420607
        size_b: 0.09915145615060408
        thickness: 0.010902841076599439
        pose: {x: -0.010848070509514834, y: 0.031837743282202846, yaw: -0.26342623793481446}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.05684008657846894
        size_b: 0.07421657718650346
        thickness: 0.015176736851334954
        pose: {x: 0.004741932426374551, y: -0.012386438104284747, yaw: 3.06143239209387}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05890046809320383
        size_b: 0.07540057906030692
        thickness: 0.01144425294759713
        pose: {x: -0.1456839071971929, y: 0.09837214644148357, yaw: -1.565284571760172}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.047716689755423876
        size_b: 0.08360990900618269
        thickness: 0.010870006379217942
        pose: {x: -0.08679531367959298, y: 0.0946267020974858, yaw: 0.6685235953185966}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.046217474178905364
        size_b: 0.07449593543975547
        thickness: 0.014366911905914975
        pose: {x: 0.06733383975091217, y: 0.05571685298214088, yaw: 1.3825345579870483}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.0468858777876571
        size_b: 0.044765761758985945
        thickness: 0.013773209217055524
        pose: {x: -0.15179308528431557, y: -0.02343096162667005, yaw: 1.268543991986263}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06049345407603883
        size_b: 0.0538971936164346
        thickness: 0.012777532512883865
        pose: {x: 0.1391865168203533, y: -0.050718868267034645, yaw: 1.4949289252754268}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09016869063279878
        size_b: 0.08523829353022605
        thickness: 0.012882349935702522
        pose: {x: -0.04462369412807554, y: -0.07039975165250759, yaw: 0.588287806026663}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0411636020607194
        size_b: 0.04472212790306487
        thickness: 0.014989115418061617
        pose: {x: 0.12589912808190298, y: 0.08957105604634721, yaw: 0.8472625424553248}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08378736325568333
        size_b: 0.0811340133614914
        thickness: 0.011361103552765213
        pose: {x: 0.048692284270143354, y: -0.06881671688647148, yaw: -3.0639155050111864}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.09601191618245464
        size_b: 0.08523920507544396
        thickness: 0.014469131706349937
        pose: {x: -0.0769614847303748, y: -0.07471786771862247, yaw: -0.31391937947653936}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06301101451193887
        size_b: 0.06684676483743529
        thickness: 0.0169666046469924
        pose: {x: -0.1408927865104289, y: -0.024374523999765363, yaw: -0.0013867344094431466}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04302091118786928
        size_b: 0.07400820476545106
        thickness: 0.014576531369530861
        pose: {x: 0.08219052233463944, y: -0.04425293771827157, yaw: 1.164945310343092}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07087677910660364
        size_b: 0.041762374451495395
        thickness: 0.01471805043829349
        pose: {x: -0.027019198203961287, y: 0.07061003754977199, yaw: 2.8697583573213166}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07859998899715348
        size_b: 0.08894245130542845
        thickness: 0.019531794165122643
        pose: {x: 0.06811030542462343, y: 0.09885160354472855, yaw: 0.7961762358993107}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046543825888704864
        size_b: 0.09962257944431796
        thickness: 0.010915868365349501
        pose: {x: 0.036373780636832304, y: -0.022382954087621643, yaw: -2.8622747765563155}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0638661171206331
        size_b: 0.07604568016743912
        thickness: 0.013850875915884596
        pose: {x: 0.08675202733147366, y: 0.022491309500427714, yaw: 0.8391171271587612}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06102813141387712
        size_b: 0.055477683714288746
        thickness: 0.019513884652472748
        pose: {x: -0.09935235828004668, y: 0.07115612564407953, yaw: 0.9864863776103023}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04604735456507651
        size_b: 0.04121315099076435
        thickness: 0.013355819428418682
        pose: {x: 0.1507458746603398, y: -0.054734190465072885, yaw: -2.309338093855969}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.08294727366492322
        size_b: 0.08048160643983082
        thickness: 0.018084099976373984
        pose: {x: 0.024844039812267682, y: 0.06627933792104876, yaw: 0.9286259286811873}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07597704364293795
        size_b: 0.08811710108287532
        thickness: 0.010887847720044821
        pose: {x: 0.1247927115189448, y: -0.050214338583061055, yaw: 2.0821470837567855}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08622106198319142
        size_b: 0.060718618806191005
        thickness: 0.013963907652894115
        pose: {x: -0.09123060570992185, y: -0.055794809192439315, yaw: 1.9276998013872726}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07191530092401022
        size_b: 0.08057381082826136
        thickness: 0.01900483796151256
        pose: {x: -0.11642130063290733, y: 0.028060500328523946, yaw: 1.0023744465424622}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06805033363049748
        size_b: 0.08508541240627068
        thickness: 0.013502702097959894
        pose: {x: 0.032078076081057616, y: -0.10479127565413943, yaw: -1.7432020848060092}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06813670048557943
        size_b: 0.0763288378364878
        thickness: 0.015789409585019717
        pose: {x: 0.1503449239279809, y: 0.07778145024465957, yaw: -2.609456948074315}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0533499862202866
        size_b: 0.0613690997936703
        thickness: 0.016155570833221833
        pose: {x: -0.05490236367854534, y: 0.0936846173893355, yaw: 0.22663835693634793}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06311893541279365
        size_b: 0.09072042276683871
        thickness: 0.015565771325864558
        pose: {x: 0.07599573520335076, y: -0.01823056388902354, yaw: -1.061030175135385}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06775096185495151
        size_b: 0.05421424361493861
        thickness: 0.013848102228503797
        pose: {x: -0.02410459402971027, y: -0.018879227111084848, yaw: -0.05675095386843765}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04187029194898739
        size_b: 0.0563507308727543
        thickness: 0.010827962841216326
        pose: {x: 0.03751921741733322, y: 0.08684581464610053, yaw: 0.476948421158514}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04179316075278651
        size_b: 0.06193420938042808
        thickness: 0.01992109123269163
        pose: {x: 0.040415108866843935, y: -0.006824944049601378, yaw: 1.4585196593610519}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08070826813614054
        size_b: 0.04777265385426837
        thickness: 0.01055506641821076
        pose: {x: -0.0006834415466281107, y: 0.03466662400301368, yaw: -0.07335163913230458}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.058428581259033864
        size_b: 0.08942930789273917
        thickness: 0.014733053541592694
        pose: {x: 0.12854045754586965, y: 0.053368211286468875, yaw: 1.8255384091897993}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09125939049138854
        size_b: 0.06487033800761036
        thickness: 0.016226646929733277
        pose: {x: -0.07135670641989883, y: 0.09981659639930071, yaw: -2.668905167618028}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06688359093681587
        size_b: 0.06454652585023143
        thickness: 0.01514897778893521
        pose: {x: -0.06577490080102498, y: -0.10066883120436917, yaw: -0.5391465771309325}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08675020375284836
        size_b: 0.08540624701031355
        thickness: 0.011093914234203655
        pose: {x: 0.1125983939602104, y: -0.026770697505946683, yaw: -1.0731362417497925}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06117134552537473
        size_b: 0.05085493888894362
        thickness: 0.014248763345695203
        pose: {x: -0.10962596487534035, y: -0.029948134154794095, yaw: -1.3814790253316815}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07105877918802544
        size_b: 0.047107298523702545
        thickness: 0.01246931867606823
        pose: {x: 0.055877546594046146, y: -0.08515909685796023, yaw: -0.14321767946830066}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.06542294373301132
        size_b: 0.05996474372268493
        thickness: 0.01791522727292185
        pose: {x: -0.0850078077043605, y: 0.05320795429066322, yaw: -2.1887665830760845}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06919125936526971
        size_b: 0.04709439264347912
        thickness: 0.017597783604244292
        pose: {x: 0.0025785980658326324, y: -0.02326224638006269, yaw: -2.0198590501827662}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.043711328637721196
        size_b: 0.058792055417518196
        thickness: 0.011464388199001967
        pose: {x: 0.011502075638172737, y: 0.1148973475886832, yaw: 0.1686460232346607}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06793568434021001
        size_b: 0.05868320456661656
        thickness: 0.01734115693844166
        pose: {x: 0.10187319494387767, y: -0.0023904436191585776, yaw: 2.0892988057419544}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05910112723108317
        size_b: 0.07192889956725
        thickness: 0.010858724642816042
        pose: {x: 0.020611363233122126, y: -0.10013927847094897, yaw: 0.621817441702162}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06215178378479204
        size_b: 0.04120268820152289
        thickness: 0.011215506938995146
        pose: {x: 0.10266477846666841, y: 0.06045043368373204, yaw: 2.903470765344885}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04517282044571908
        size_b: 0.05110148203100097
        thickness: 0.01996685921699751
        pose: {x: 0.08327412755271726, y: -0.08514966978960356, yaw: 2.9238226897332886}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05415094792739865
        size_b: 0.07978742087629007
        thickness: 0.01405526963132408
        pose: {x: -0.12378928229159405, y: -0.022252163836591232, yaw: 2.3821956231301256}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06497507387216597
        size_b: 0.055422006458449004
        thickness: 0.012943348301139135
        pose: {x: -0.06547871656582027, y: -0.063280605816606, yaw: -0.8518276332613799}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06774152874355834
        size_b: 0.056121102616477556
        thickness: 0.014787458563796627
        pose: {x: 0.03504281866157749, y: 0.07885670432443218, yaw: -2.99675830775754}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04973279027797855
        size_b: 0.08315820435958776
        thickness: 0.013382577575983412
        pose: {x: -0.13552570551167065, y: -0.02164251855088556, yaw: 3.0147567673465456}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0512981735506718
        size_b: 0.06843432655507699
        thickness: 0.019660057001896544
        pose: {x: -0.11410907429614112, y: 0.0912698000088292, yaw: -1.0286215260939153}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05834986055649233
        size_b: 0.07189122728732625
        thickness: 0.013175895708479636
        pose: {x: -0.13705156063588347, y: -0.10623744855347485, yaw: -1.795826955751209}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07521364302917342
        size_b: 0.06702183082269816
        thickness: 0.019903236537304497
        pose: {x: 0.01491732173293514, y: -0.0009543136035378152, yaw: -0.36651408976049993}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07641013299252589
        size_b: 0.09893957990186335
        thickness: 0.014886116974522662
        pose: {x: 0.08894602531645965, y: -0.07251948253725635, yaw: -2.6052036185565046}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04440686406995953
        size_b: 0.08323927638053052
        thickness: 0.016504934422279398
        pose: {x: -0.05561374838483478, y: -0.07515680918576598, yaw: -1.3421397558512862}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07267697949034763
        size_b: 0.08112586634843567
        thickness: 0.019077704983469133
        pose: {x: 0.11283202190920041, y: 0.040011947252042046, yaw: 1.4951320691480996}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05395092421187492
        size_b: 0.07943605285854002
        thickness: 0.015931973617894536
        pose: {x: -0.04404793564615708, y: 0.05967382362634449, yaw: -0.5229194917422322}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.057147065527393896
        size_b: 0.05757699955936346
        thickness: 0.01422673998631132
        pose: {x: 0.01059601766706092, y: 0.09603682339099873, yaw: -1.4105703268843732}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07383770614386834
        size_b: 0.047502961175666686
        thickness: 0.01609118554433
        pose: {x: 0.11797090340907582, y: 0.08460226707974464, yaw: -2.4541674380600216}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05254435521166689
        size_b: 0.09192027321159224
        thickness: 0.019933517672012
        pose: {x: 0.1466169242294422, y: -0.023142493782405377, yaw: 0.6422130955304026}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0645383906108967
        size_b: 0.04408814696654111
        thickness: 0.012358484039320898
        pose: {x: -0.07172763628230697, y: 0.013233009555207953, yaw: -0.7412969957003748}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05690210558333822
        size_b: 0.0452825296576701
        thickness: 0.010303647251976543
        pose: {x: -0.12596987870689816, y: -0.03932782067968006, yaw: 2.6745980759307946}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07306486246715238
        size_b: 0.08465361978026724
        thickness: 0.013409829248584557
        pose: {x: -0.12558167778618895, y: 0.07345510178815165, yaw: -0.5007644611264834}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04664172187677477
        size_b: 0.05886684272203009
        thickness: 0.013042137783637815
        pose: {x: -0.08907378405982756, y: -0.08652488470046402, yaw: 0.3658677606698606}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.0826361726972569
        size_b: 0.0453688397016927
        thickness: 0.014017050264816639
        pose: {x: 0.024168026811296456, y: -0.029679687308540217, yaw: 0.922545236134888}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07101622942447564
        size_b: 0.048452700131864604
        thickness: 0.01220793984288359
        pose: {x: 0.11520440519794492, y: -0.08779664666458266, yaw: -0.5611722918628308}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07980800644238335
        size_b: 0.061582123145397405
        thickness: 0.014672342121953452
        pose: {x: -0.08492405484008136, y: -0.10402524958095621, yaw: 3.0924079575891588}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06138781071980948
        size_b: 0.09580078524762718
        thickness: 0.014494074775941723
        pose: {x: 0.12471649762278261, y: 0.025837218230927578, yaw: -2.652628398139901}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04839834979010297
        size_b: 0.059039272690752376
        thickness: 0.014410109091592054
        pose: {x: 0.005399728487429867, y: -0.11499068289345285, yaw: 1.6901036695804246}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0889020438833378
        size_b: 0.08997002100947377
        thickness: 0.0127355655959363
        pose: {x: -0.12481804831259921, y: 0.08603121786164145, yaw: 2.220079387675847}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06090632601334964
        size_b: 0.04197870478293177
        thickness: 0.012330814836579582
        pose: {x: 0.04055512051401364, y: 0.06135351019704971, yaw: -1.5163888630456532}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.047835335606637476
        size_b: 0.06792423904367048
        thickness: 0.019428944728447042
        pose: {x: 0.1535619847429466, y: -0.07148985456197199, yaw: 3.074550150288232}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09076742031506922
        size_b: 0.07307355963893039
        thickness: 0.019666519416898474
        pose: {x: 0.09595487191592542, y: -0.08445018335131382, yaw: -0.26398957119554023}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05381656349944744
        size_b: 0.05233531285075442
        thickness: 0.017333324289402617
        pose: {x: -0.057722611591715295, y: 0.006423328928979594, yaw: -1.6023297693518785}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04905055212642835
        size_b: 0.06918121411157384
        thickness: 0.012658198239979948
        pose: {x: 0.025551983191845595, y: -0.015222345713805013, yaw: 2.058853203642692}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.04882543674417947
        size_b: 0.08341271905944683
        thickness: 0.01846877187766357
        pose: {x: -0.09523904885327363, y: 0.07887207669322346, yaw: -3.0138053816593056}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04235617816997911
        size_b: 0.05265818483011489
        thickness: 0.013179575442121377
        pose: {x: 0.01390693263334672, y: 0.11175925304537909, yaw: 1.0483491752960301}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06653728272732866
        size_b: 0.06262601308641559
        thickness: 0.01765901014980701
        pose: {x: 0.12605610003953435, y: -0.014861309856356086, yaw: 2.2587673753982314}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047620636514793736
        size_b: 0.06604364291887843
        thickness: 0.016617431187426604
        pose: {x: -0.0020972499653292287, y: 0.04036073463983955, yaw: -2.085836911741664}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06748796834585115
        size_b: 0.053000640232106384
        thickness: 0.016798804995796578
        pose: {x: -0.11790101335974522, y: -0.07337267586233692, yaw: -2.3283288548486496}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07584857179605
        size_b: 0.04484069528150153
        thickness: 0.01361203012953223
        pose: {x: 0.059040338070348614, y: 0.05336568763750424, yaw: -1.2773772393745297}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07007787671569024
        size_b: 0.08191903199329849
        thickness: 0.01707987754350676
        pose: {x: 0.07246321066898645, y: -0.09644543714232764, yaw: -0.35601490748454623}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09807441834038849
        size_b: 0.07802999169900517
        thickness: 0.015563953057120038
        pose: {x: -0.0060110267131262, y: -0.07274910672039066, yaw: -0.8107005898134783}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.055230643776149745
        size_b: 0.09735474793690817
        thickness: 0.016831574835101427
        pose: {x: -0.085913287335357, y: 0.0012238325215788715, yaw: 1.085912416134331}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.0617027371981419
        size_b: 0.092793695056364
        thickness: 0.011646575208965598
        pose: {x: -0.02195390970388683, y: -0.06804058785951882, yaw: -3.0600522384783817}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06936685594411221
        size_b: 0.08455512551014258
        thickness: 0.015324073622124141
        pose: {x: -0.11732497810224005, y: -0.018661506884402324, yaw: -2.673148297483362}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06372338979439152
        size_b: 0.057048485869232
        thickness: 0.015316629727411645
        pose: {x: -0.1346187963691174, y: 0.1062196797672876, yaw: -0.1339689209370003}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05932274244994066
        size_b: 0.0934008349346677
        thickness: 0.013979723996181592
        pose: {x: 0.050790828466506954, y: -0.08106180210963518, yaw: -0.3295634558615754}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08421330522994036
        size_b: 0.07471906066757011
        thickness: 0.01988619096009176
        pose: {x: -0.049685452409119396, y: 0.0861220460875432, yaw: -0.2183425659776952}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.08486951399061257
        size_b: 0.06915028089554867
        thickness: 0.012234052451488226
        pose: {x: 0.09903279052510919, y: 0.06144120733796141, yaw: -2.9979219103068764}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.055657356519809395
        size_b: 0.0796528748237198
        thickness: 0.0113138041795421
        pose: {x: 0.13226456981869308, y: -0.06286678161559864, yaw: 1.9667391843907307}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06833420428913504
        size_b: 0.07027197571490282
        thickness: 0.014645908364494467
        pose: {x: 0.0686687366234569, y: -0.019340243715185765, yaw: 0.14104585093246902}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05247261371217277
        size_b: 0.06801316784789695
        thickness: 0.017069195792286572
        pose: {x: 0.022865500297315183, y: 0.057477959377702836, yaw: -1.7533272574833643}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06361434897178182
        size_b: 0.06879685909047822
        thickness: 0.019197860514723313
        pose: {x: 0.015491498684954502, y: 0.047917576564949216, yaw: 0.1825236772607144}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06878336848897322
        size_b: 0.08109119330009165
        thickness: 0.013888375288386996
        pose: {x: -0.05658740478453626, y: 0.09728774920002056, yaw: 0.35682391563171434}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.051140688508235284
        size_b: 0.08984947868041188
        thickness: 0.013368241120017055
        pose: {x: -0.09413420664768755, y: -0.09243317853263304, yaw: -1.2640398606851166}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09722137988270689
        size_b: 0.07742572580716933
        thickness: 0.01497464215546205
        pose: {x: 0.05390813627260346, y: -0.059193939279823096, yaw: 0.5635642122695663}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06353907755245597
        size_b: 0.04249276777091727
        thickness: 0.012085627099427959
        pose: {x: 0.07941612316189303, y: 0.0443211857537987, yaw: 1.4405268189948046}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.043976983853088306
        size_b: 0.05972285173289606
        thickness: 0.016212560958554292
        pose: {x: 0.14809193315772554, y: -0.07673573400802244, yaw: 2.6994165853912646}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0609716744508876
        size_b: 0.09326846948658984
        thickness: 0.013997319702585581
        pose: {x: -0.13573443120770737, y: 0.060602485732256156, yaw: 1.3171557436476489}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08728622084068509
        size_b: 0.09863599317220292
        thickness: 0.012547643905973547
        pose: {x: -0.08390102334412917, y: -0.009941796908430306, yaw: 1.837266595580397}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0666472895730779
        size_b: 0.042644205623657935
        thickness: 0.01987204008446844
        pose: {x: 0.027352590535104804, y: 0.11111184975945276, yaw: 2.93178911733055}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04215198075267769
        size_b: 0.048286518378897754
        thickness: 0.016870849464595036
        pose: {x: -0.03991470547286638, y: -0.07688600852499503, yaw: 1.1993121927734602}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05943092021347468
        size_b: 0.08176601017009746
        thickness: 0.015771045709079667
        pose: {x: 0.06549607669909391, y: -0.08849846914143307, yaw: -1.381067568319309}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08641105246585867
        size_b: 0.055747602224783296
        thickness: 0.01805916072180912
        pose: {x: -0.11029167347755874, y: 0.07072733449683274, yaw: -0.28615422275923397}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.049901940840811926
        size_b: 0.049322152426059
        thickness: 0.012633576085829863
        pose: {x: 0.003121204272529321, y: 0.05102306791918104, yaw: -0.6161605336386495}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09407950868576967
        size_b: 0.04317797767745318
        thickness: 0.014705768228433976
        pose: {x: -0.010587422448911338, y: -0.02666062335331995, yaw: 2.6656452817781053}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08266479607266108
        size_b: 0.09433097491917355
        thickness: 0.016970313011303997
        pose: {x: 0.10695337203187885, y: 0.015975246636293322, yaw: 2.253801070276362}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06371416641358699
        size_b: 0.08284286018068246
        thickness: 0.012333871520100608
        pose: {x: -0.10877697321258539, y: -0.09523811180854555, yaw: -2.16876903976982}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06523115652600756
        size_b: 0.08097919388843254
        thickness: 0.01207847200291934
        pose: {x: 0.11259310610858128, y: 0.09888129240510049, yaw: -2.012872871808501}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060643341135644374
        size_b: 0.05249635326739971
        thickness: 0.016182421363873167
        pose: {x: -0.12515060214412083, y: 0.011303899977163356, yaw: 1.0924429509661424}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.05204975223267304
        size_b: 0.06358963601638212
        thickness: 0.018942261437917125
        pose: {x: -0.0024985054689579955, y: 0.1014062687013206, yaw: -0.5912408554001765}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07464107472762
        size_b: 0.05615976061908926
        thickness: 0.014900114930930594
        pose: {x: 0.07454059642212688, y: -0.06319469661453984, yaw: -1.672584181251565}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07774411431429362
        size_b: 0.07051523430541509
        thickness: 0.017837184734447037
        pose: {x: 0.14622812402224813, y: -0.06083203859134302, yaw: 1.9979844087442107}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06041495230234127
        size_b: 0.0922456426439615
        thickness: 0.015718818075788128
        pose: {x: -0.056040338061041264, y: -0.01316489741089924, yaw: -1.550997302886587}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06758062315085621
        size_b: 0.08629741971315918
        thickness: 0.011039666310436833
        pose: {x: -0.009253527682635099, y: -0.08078737667529912, yaw: 0.3603288574769281}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04070199943787919
        size_b: 0.0738086347255044
        thickness: 0.013131090353915544
        pose: {x: -0.04035872879873892, y: 0.0514735599352725, yaw: -1.2636998341410304}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07902611609668203
        size_b: 0.04716627551942862
        thickness: 0.01930333546217314
        pose: {x: -0.1323042602383394, y: -0.034692803532833036, yaw: -2.8564111898649553}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07210316175379314
        size_b: 0.07163018909512503
        thickness: 0.019094624866835684
        pose: {x: -0.10582131052343659, y: 0.08458468242761483, yaw: 2.891612764455518}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04631983051942411
        size_b: 0.08537149526879746
        thickness: 0.016107704524502116
        pose: {x: 0.08514607001589033, y: 0.05529999759324272, yaw: -0.9721986155107092}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06717255044297116
        size_b: 0.06884827661215738
        thickness: 0.011203674382204952
        pose: {x: -0.0932370626286521, y: 0.08551782136811859, yaw: -0.8066907648124633}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05074425295475238
        size_b: 0.04782308342827483
        thickness: 0.015916790824399098
        pose: {x: -0.10892275959243602, y: -0.09694643570361702, yaw: -0.5537322036640417}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08995412903709646
        size_b: 0.05325110409152411
        thickness: 0.010983774225793422
        pose: {x: 0.012500281694920151, y: 0.053748561674966305, yaw: 0.7931656471088435}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09146146476584158
        size_b: 0.06625307477879888
        thickness: 0.01851322547889058
        pose: {x: 0.1160813106850335, y: -0.02802754188135438, yaw: -2.997544974162764}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050496090021371044
        size_b: 0.041904419495287816
        thickness: 0.019348945171560616
        pose: {x: -0.05617879567439667, y: 0.034678755853727206, yaw: -0.17752316595578144}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08702475097776383
        size_b: 0.04506389318954286
        thickness: 0.015165802480678501
        pose: {x: -0.08531616513281316, y: -0.03944763882984027, yaw: -0.04396086952611933}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09721462896556363
        size_b: 0.09272648909770048
        thickness: 0.014401265051650583
        pose: {x: 0.12835885278965556, y: 0.08759046544219487, yaw: -2.4069883702329493}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04861648208894206
        size_b: 0.05808407318690295
        thickness: 0.015133091478842179
        pose: {x: -0.13179667715961643, y: 0.03918190411324418, yaw: -1.9099448843680118}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09187526890653074
        size_b: 0.052506854467190105
        thickness: 0.01103738403070216
        pose: {x: 0.05951878388044518, y: -0.07134329514515533, yaw: -0.1261933048052004}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04475859362028053
        size_b: 0.06411533572783701
        thickness: 0.018401446478217173
        pose: {x: 0.13992434578512028, y: 0.08166347816894329, yaw: 1.7992242458319812}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08579021811726872
        size_b: 0.06029501796135958
        thickness: 0.011825950749023456
        pose: {x: 0.06762989578975112, y: -0.07791375608070467, yaw: -1.871525658012347}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.060929306436052544
        size_b: 0.07440465881323657
        thickness: 0.014691906450817355
        pose: {x: 0.13120463506106292, y: 0.01397997724237418, yaw: -1.3234226960758906}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04769941359841272
        size_b: 0.08559930553016916
        thickness: 0.012907753089969515
        pose: {x: 0.08077565129950912, y: 0.07433900363847837, yaw: 1.2852524605686302}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07477248398070988
        size_b: 0.04696426899395535
        thickness: 0.01949785553395969
        pose: {x: -0.14083527517214278, y: -0.09546974668661781, yaw: 0.8961953337814874}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09789774315442612
        size_b: 0.08315797506321215
        thickness: 0.017545020561910873
        pose: {x: -0.07350825882078608, y: -0.005692481741407823, yaw: -2.814815186574834}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04068812331962905
        size_b: 0.07120494893861738
        thickness: 0.019999144742464805
        pose: {x: 0.005332365805409689, y: 0.08505589843642009, yaw: 1.7072091590518514}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06111016781909531
        size_b: 0.04905754231634428
        thickness: 0.01506150296245888
        pose: {x: -0.1388417732510429, y: 0.06002947677691611, yaw: 1.7018910048005775}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.059184660798567414
        size_b: 0.07488578577674314
        thickness: 0.019798453876352623
        pose: {x: 0.13677694825379735, y: -0.055356722444761114, yaw: 3.0926930081354875}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.060342967550065456
        size_b: 0.08259473739766593
        thickness: 0.014513500018167385
        pose: {x: 0.044157941783184246, y: 0.010647147450590061, yaw: 1.5497581258839919}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08337629262065005
        size_b: 0.04137620750036687
        thickness: 0.013981023618165632
        pose: {x: 0.1289219423216745, y: -0.015876640185632007, yaw: 1.8567897498419326}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09497799268577758
        size_b: 0.05418093325226358
        thickness: 0.014534722628372194
        pose: {x: -0.034957010118047166, y: 0.06942102119400817, yaw: -2.4491362075769803}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07855838056373243
        size_b: 0.06229154654635734
        thickness: 0.019111842501326838
        pose: {x: 0.04678848990454837, y: -0.06447903024991962, yaw: -1.1664434918632935}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04392679163708283
        size_b: 0.05076440696143731
        thickness: 0.014351983877627383
        pose: {x: -0.13914679335517707, y: 0.02313050351281909, yaw: 0.4873500234714814}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.056975585618084634
        size_b: 0.05632977258445382
        thickness: 0.010519815205682409
        pose: {x: -0.15423898585701984, y: 0.09171971009242241, yaw: 0.5089853092970587}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.049763804215846814
        size_b: 0.08214720709399571
        thickness: 0.015648046425714972
        pose: {x: -0.05300702274823216, y: -0.0695312492747659, yaw: 2.2525871884280564}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0728289106754201
        size_b: 0.042612210399794306
        thickness: 0.014200293666305399
        pose: {x: -0.06865263622289797, y: 0.0006899579795343613, yaw: -2.464559667408465}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0680615036861327
        size_b: 0.059889310527493675
        thickness: 0.010550565896376454
        pose: {x: 0.08024739495864511, y: 0.08455446813191608, yaw: 1.6818695640075383}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.08716278242047917
        size_b: 0.07326562343257847
        thickness: 0.018872684467262455
        pose: {x: -0.03850606404690968, y: -0.07109022405428163, yaw: 0.2544361259567678}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04063336708786058
        size_b: 0.06253111046601345
        thickness: 0.014352133573168346
        pose: {x: 0.13308245090038254, y: -0.0383541063426493, yaw: 0.8982141562706953}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.047521761656259265
        size_b: 0.05151342173888829
        thickness: 0.014527578954047046
        pose: {x: 0.11422916031792371, y: 0.10296981926752694, yaw: 1.4144246054476692}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05063651882841422
        size_b: 0.09158658417832563
        thickness: 0.01140657928662344
        pose: {x: 0.0005150285579090252, y: 0.005150120873169489, yaw: -1.0662644045899987}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06446924638413642
        size_b: 0.08692033437079175
        thickness: 0.01460057778647389
        pose: {x: -0.09662437398208402, y: 0.0009544168505892514, yaw: 0.16941876369569675}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.054826524690803596
        size_b: 0.06938767769396358
        thickness: 0.01800066382901184
        pose: {x: 0.053402097145160615, y: 0.06050381244760167, yaw: 0.645654117582783}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.058886509640838726
        size_b: 0.08403446184009032
        thickness: 0.015104379251784511
        pose: {x: -0.10760211322581598, y: -0.08852546636721886, yaw: 2.5177849028757553}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.09262676580111298
        size_b: 0.05535460746119168
        thickness: 0.013014994407470332
        pose: {x: 0.06404878428412178, y: -0.06941471857462297, yaw: -2.6160936920667384}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06001298035062615
        size_b: 0.0463981211990365
        thickness: 0.017065341043571804
        pose: {x: -0.03548022435136647, y: 0.07449396511263687, yaw: -1.5332684150442233}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.04140117090674836
        size_b: 0.0507219083975223
        thickness: 0.014882666002609016
        pose: {x: -0.12573034089847793, y: 0.10835197987944642, yaw: 1.277990921453541}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06320715557260295
        size_b: 0.040298211607465675
        thickness: 0.017821969622987273
        pose: {x: -0.006296587040248658, y: 0.07433018936723434, yaw: 0.6022377373476142}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06087408471061605
        size_b: 0.05596671121124287
        thickness: 0.012533956983387476
        pose: {x: -0.1203081916624894, y: -0.07500172693813166, yaw: 0.6506483884504557}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08879781164408715
        size_b: 0.05493920808288304
        thickness: 0.010053270532379534
        pose: {x: 0.028515296132188256, y: -0.09304870579918306, yaw: -2.227350849992916}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.0414519104387116
        size_b: 0.06021225302195337
        thickness: 0.010462080777751626
        pose: {x: -0.061261552156910856, y: 0.08227697578126472, yaw: -2.5284021544376625}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07401407478906927
        size_b: 0.07590850812768499
        thickness: 0.01179673602947815
        pose: {x: 0.08283831099091413, y: 0.014946876524101926, yaw: -2.5689242345338816}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05428938640392971
        size_b: 0.052006158649248735
        thickness: 0.013949145672081576
        pose: {x: 0.15270847149633135, y: 0.03579242470044669, yaw: -0.07828293005052611}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05597590987706169
        size_b: 0.06066158196826904
        thickness: 0.011802024729961346
        pose: {x: -0.06761611568244882, y: 0.0023823899973606233, yaw: 2.588045593297343}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09329245923142178
        size_b: 0.040833324880008244
        thickness: 0.01275923864607453
        pose: {x: -0.013952399077168637, y: -0.045885403310846506, yaw: 0.8330738780432827}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.0685257190183092
        size_b: 0.06626466837424025
        thickness: 0.019559534809017037
        pose: {x: -0.06615081056059512, y: -0.10028595433044771, yaw: -1.6070130021434204}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07514383876365614
        size_b: 0.09596016674460772
        thickness: 0.017220297203760233
        pose: {x: 0.07079243743802396, y: 0.07325451098484051, yaw: 0.5978619822375082}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09212795837891148
        size_b: 0.05975947607878691
        thickness: 0.011590435040490682
        pose: {x: 0.14205588384115528, y: 0.013322562339494054, yaw: -0.7878410258418946}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09597054976420508
        size_b: 0.06671809012025476
        thickness: 0.014062147213018586
        pose: {x: -0.14651089861754826, y: 0.04010234712691432, yaw: -1.4210210015765776}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08839384500303434
        size_b: 0.06433819853650333
        thickness: 0.013425508443430084
        pose: {x: -0.08230297151726909, y: -0.018403163059410643, yaw: -0.07091005041963161}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05893506798132196
        size_b: 0.08656181994890791
        thickness: 0.012310214662299694
        pose: {x: 0.1271263000227906, y: -0.08823015331519374, yaw: 2.865056072015106}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04814289453860762
        size_b: 0.0835003517109462
        thickness: 0.01584887595212615
        pose: {x: 0.04973517518716106, y: -0.046969302744286304, yaw: 2.23860895126736}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07020824794167435
        size_b: 0.08195945319898429
        thickness: 0.01625525963720257
        pose: {x: 0.0011686437447385734, y: 0.028637761682864055, yaw: 0.6933504921974358}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04457650416401711
        size_b: 0.05121674564185463
        thickness: 0.014977702463362916
        pose: {x: -0.05472364795431747, y: 0.09113273143508122, yaw: 0.36446007944134173}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06298695894285879
        size_b: 0.06611706165355542
        thickness: 0.016173354431172255
        pose: {x: -0.030273137230136943, y: -0.06247748539083817, yaw: -1.7141564351054963}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07673187719072247
        size_b: 0.08213065413601162
        thickness: 0.010884727788211389
        pose: {x: -0.09945674625498738, y: -0.07198281036069079, yaw: 1.6750274880108629}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07517633826909813
        size_b: 0.045257651203116846
        thickness: 0.01319053395191687
        pose: {x: 0.015568035396387209, y: 0.09475801840582934, yaw: -1.7919294795356764}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04135456259366488
        size_b: 0.09987676434290238
        thickness: 0.016230603563521014
        pose: {x: -0.1318646021909273, y: 0.009204778800360053, yaw: -0.12994470900484023}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06467049210552545
        size_b: 0.04050878971298687
        thickness: 0.014549565614871082
        pose: {x: 0.09326458244113753, y: 0.08915892450531537, yaw: 2.1854441765569463}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05899850809786039
        size_b: 0.05975564738975621
        thickness: 0.010773361461519212
        pose: {x: 0.11213009600602872, y: -0.08761860131853995, yaw: 2.677367638514501}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08395121542714275
        size_b: 0.0933963527845182
        thickness: 0.015605466004994156
        pose: {x: 0.046401245782681205, y: -0.0033183066306925746, yaw: 3.067022602260062}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05156694858482255
        size_b: 0.052858227724925856
        thickness: 0.013858001273787238
        pose: {x: 0.13625919273044565, y: -0.024492777149884654, yaw: 2.255838719377577}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09201921973036448
        size_b: 0.05062675820407219
        thickness: 0.013991200332656323
        pose: {x: -0.06045518335474688, y: 0.08117244380478641, yaw: 3.0459923450186475}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.09256067568331865
        size_b: 0.05415382733422864
        thickness: 0.01115555350665079
        pose: {x: -0.05684965366098879, y: -0.06745954256592863, yaw: -0.43224418225257555}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0524233361060186
        size_b: 0.05991397164952428
        thickness: 0.019922914606557752
        pose: {x: 0.10208595805876866, y: 0.03447163120963473, yaw: 1.3941513125684475}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04477305597322753
        size_b: 0.04975453725727289
        thickness: 0.01820816119336993
        pose: {x: -0.113004599977246, y: 0.10950300436070573, yaw: 2.02567495745111}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.051729957069043105
        size_b: 0.09740551446415316
        thickness: 0.019951893889633844
        pose: {x: 0.06610643510160058, y: 0.08132906058143385, yaw: -0.28208360306669755}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06288847458940468
        size_b: 0.06823437599259326
        thickness: 0.016450795351425455
        pose: {x: -0.07817083232852606, y: 0.068731157645227, yaw: -3.0297435186849055}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.051870876647712214
        size_b: 0.06331382597578933
        thickness: 0.01928799375362903
        pose: {x: -0.10100535065137042, y: -0.018253956764161625, yaw: 2.47373363591906}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09164406552135876
        size_b: 0.08995737820625277
        thickness: 0.011691144943540384
        pose: {x: 0.1109559544360971, y: -0.036218184145031376, yaw: -1.4848532143848467}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05072194542343615
        size_b: 0.052409643721260876
        thickness: 0.0110721447352562
        pose: {x: -0.0021785892386720906, y: 0.0944540834724179, yaw: 0.7744125727125337}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04718769263326829
        size_b: 0.086485976989019
        thickness: 0.018122114975844483
        pose: {x: 0.001844696357061193, y: 0.026135864675111087, yaw: -3.007963385058239}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.08847269881312042
        size_b: 0.0815153264993563
        thickness: 0.018965397192501007
        pose: {x: 0.0208298522640796, y: -0.0910266497463478, yaw: -1.8304303023062043}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05957931423308619
        size_b: 0.09337512278392417
        thickness: 0.01439126103342207
        pose: {x: 0.10877950954593704, y: -0.06238489907815062, yaw: 0.6414913332338719}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.048657869588205754
        size_b: 0.0702821750983229
        thickness: 0.010558756763652435
        pose: {x: 0.1241043082758175, y: 0.04435638393595498, yaw: -2.169904125227525}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05184838055217198
        size_b: 0.04086811329823292
        thickness: 0.017969091635052444
        pose: {x: 0.027930155726064637, y: 0.05387614650565892, yaw: -2.315312661776631}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07079685634239868
        size_b: 0.06365338627114882
        thickness: 0.013454465666114203
        pose: {x: -0.14030780092884793, y: -0.027707889664446414, yaw: -1.39433017251668}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06301002751986104
        size_b: 0.06759809741505501
        thickness: 0.019826829689017875
        pose: {x: -0.05292506410124492, y: 0.0808168669842696, yaw: 1.8700848466978215}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.041107001137955394
        size_b: 0.0858321325299901
        thickness: 0.01659671265467278
        pose: {x: 0.15911167738382662, y: -0.06444448265510022, yaw: -3.1348247461839387}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0845462834570786
        size_b: 0.040758404553502534
        thickness: 0.013066133500974774
        pose: {x: 0.0749179807253754, y: -0.005195204113193824, yaw: -2.841570972557171}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06767834878211978
        size_b: 0.05940324937390326
        thickness: 0.013810450773589476
        pose: {x: -0.0011153863581973011, y: 0.11291981647693305, yaw: 1.1933114638663582}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.049155320166265316
        size_b: 0.05798033229637839
        thickness: 0.011594158184485667
        pose: {x: -0.12483505188581473, y: -0.094822599534981, yaw: -1.0350294579524966}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08318219996277382
        size_b: 0.08720539872370156
        thickness: 0.017240362848683532
        pose: {x: -0.05555858462577638, y: 0.0587070980590613, yaw: -2.3838161828089595}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09116610608652313
        size_b: 0.06240029367980278
        thickness: 0.01124514298867569
        pose: {x: -0.04907423115594589, y: -0.037597067391418035, yaw: -2.101541060291045}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06917351073197076
        size_b: 0.04426630378513925
        thickness: 0.01852701146939842
        pose: {x: 0.05803408028798196, y: 0.09737249860649155, yaw: 2.7366466500809654}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04423897364169692
        size_b: 0.04869143861613343
        thickness: 0.015204476580208608
        pose: {x: 0.15779963952650847, y: -0.1143943792676288, yaw: -3.019974633595048}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0572449534393628
        size_b: 0.048283271932756305
        thickness: 0.017778034348013744
        pose: {x: 0.0021088619204674697, y: 0.0886181309689967, yaw: 0.7639679878829901}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051138685469736773
        size_b: 0.06963186284765249
        thickness: 0.010176644318945618
        pose: {x: 0.12068185661752087, y: 0.06533871251688547, yaw: 2.6512767449303283}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041924211311238475
        size_b: 0.06363420268358608
        thickness: 0.017868125135092762
        pose: {x: 0.11825945522580492, y: -0.04285579072296432, yaw: 0.819773461112614}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.093730718693698
        size_b: 0.09190442369028234
        thickness: 0.015596999145902866
        pose: {x: 0.04687036990485938, y: -0.004384396759165243, yaw: -1.2975638840555028}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.07043000723205074
        size_b: 0.06694660669429527
        thickness: 0.012188435253401575
        pose: {x: 0.046695276614038744, y: -0.035299491455301285, yaw: 0.5077039149697713}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04780178924771454
        size_b: 0.04054900761730921
        thickness: 0.018289739610268065
        pose: {x: -0.10259560919699928, y: 0.07551161167508674, yaw: 1.112766326289317}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09263520233854536
        size_b: 0.06168041651054364
        thickness: 0.011174580193431424
        pose: {x: 0.06258378972619741, y: 0.07699549235764724, yaw: 1.974644271995702}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07308817930823919
        size_b: 0.08674166992366532
        thickness: 0.01854902857741638
        pose: {x: 0.1378605546453863, y: -0.09914408124015406, yaw: -1.5671550540484487}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06978862443920199
        size_b: 0.061439951303373166
        thickness: 0.01563004845801699
        pose: {x: 0.1369004086394919, y: -0.02030402123759721, yaw: -1.510495331564116}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06233526489889149
        size_b: 0.07409147606852462
        thickness: 0.015635976733433907
        pose: {x: 0.0024629473633364374, y: 0.020193550488853934, yaw: -2.702449568822319}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07396322772807053
        size_b: 0.05181233757089466
        thickness: 0.010527007413608444
        pose: {x: -0.03276581792338565, y: -0.0956740696217931, yaw: -0.4492752890137006}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04104395861591248
        size_b: 0.07329326007758483
        thickness: 0.013361259747363928
        pose: {x: 0.15654674275934885, y: 0.08848686425149177, yaw: 3.0567409457704624}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.0796095293858237
        size_b: 0.08078909694195004
        thickness: 0.010792941196706674
        pose: {x: -0.10358894609986208, y: -0.034229160258884034, yaw: 0.18029337193453987}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09733412734098298
        size_b: 0.06246947940211172
        thickness: 0.011920933163987216
        pose: {x: 0.12133908165055754, y: 0.0814337826326105, yaw: 1.2993835958013653}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05549626843181808
        size_b: 0.06026674765382337
        thickness: 0.01896537008514202
        pose: {x: 0.11630658960569643, y: -0.050216471703344034, yaw: -2.265506067639179}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0710834793980499
        size_b: 0.05872237584945546
        thickness: 0.018436465713505466
        pose: {x: 0.00033035592462205, y: 0.07961591226884204, yaw: 0.2583971470609998}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05743780222109632
        size_b: 0.07293772142228858
        thickness: 0.01740775364408654
        pose: {x: 0.07202047324575997, y: 0.0009780459361237726, yaw: -0.6040638599004615}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06338614119910305
        size_b: 0.06558867487113273
        thickness: 0.017594221065374383
        pose: {x: -0.09849527476410505, y: -0.060258441335781135, yaw: 1.7170956214482285}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.056694926245160523
        size_b: 0.04704614228991263
        thickness: 0.010697608850731337
        pose: {x: -0.09973804159270362, y: 0.01658162660596066, yaw: -0.015202087375034257}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06627946153136365
        size_b: 0.06270586988290335
        thickness: 0.017549229761767367
        pose: {x: -0.030358928432992177, y: 0.011393252546035043, yaw: -1.9120314876813052}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04584278506742566
        size_b: 0.04489282884800759
        thickness: 0.012237788872297446
        pose: {x: 0.01613110997638345, y: -0.08647545519712464, yaw: 2.899444767838742}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08904558856305114
        size_b: 0.0803230206451226
        thickness: 0.011718384458486145
        pose: {x: -0.09038684492116138, y: 0.09220764499164577, yaw: -1.0054886299989638}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04820297482893319
        size_b: 0.04181784384542813
        thickness: 0.013589924357779108
        pose: {x: 0.05833076619378283, y: 0.11754926930240206, yaw: -1.0166816845317892}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0654261671948918
        size_b: 0.08946330388330313
        thickness: 0.012011341081804874
        pose: {x: 0.11903150477988547, y: -0.0941820667611184, yaw: 0.3158764509317593}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.043943324481593535
        size_b: 0.08975999804893803
        thickness: 0.011626519971917049
        pose: {x: -0.010490584471611247, y: 0.09460263459319271, yaw: 1.502071594388351}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07735758583187705
        size_b: 0.07154968813707659
        thickness: 0.011533444579869583
        pose: {x: 0.14160832648804336, y: 0.08463888435984135, yaw: 1.4507472009223834}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07487283186190787
        size_b: 0.06999682847556898
        thickness: 0.01904259912089052
        pose: {x: -0.0762139066696218, y: 0.020187182400024622, yaw: 2.8463443916212237}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07535386358195226
        size_b: 0.07858120407609752
        thickness: 0.015343114343950179
        pose: {x: -0.019427105311228543, y: -0.05294277095096231, yaw: 3.0545519695198973}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.047324989959805816
        size_b: 0.04309173524598959
        thickness: 0.01388762015680867
        pose: {x: -0.12175106531342353, y: -0.03702845949710734, yaw: -2.4136350742770114}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06657958224852195
        size_b: 0.08398842048350968
        thickness: 0.017090423623283092
        pose: {x: 0.0868998024937093, y: 0.03351295950515032, yaw: -0.06180494314087248}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0438083714154441
        size_b: 0.091035997282545
        thickness: 0.01815826194017127
        pose: {x: 0.05991895336409109, y: -0.05573436457680417, yaw: -2.309963883341786}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.042464175105880964
        size_b: 0.09119617522040274
        thickness: 0.014828508766438046
        pose: {x: -0.12978805196744403, y: -0.03849700285714078, yaw: -1.5855537222843514}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04686579588889994
        size_b: 0.07617970795262913
        thickness: 0.010081938727842297
        pose: {x: 0.13722574693989467, y: 0.09570551325320512, yaw: 0.3899826195936438}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04405952023654404
        size_b: 0.08440121287767463
        thickness: 0.017225573646964455
        pose: {x: -0.029129609225677727, y: 0.03805723090196714, yaw: 3.095748592574189}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04038157396999309
        size_b: 0.05198533423176601
        thickness: 0.014989474867931833
        pose: {x: -0.0882424008565345, y: 0.07495153794936416, yaw: -0.7292178978068069}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06153000972195817
        size_b: 0.06184388163546283
        thickness: 0.011341087190850276
        pose: {x: 0.07212079800951118, y: 0.05569958042075285, yaw: 2.9145899814722656}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04615548421436712
        size_b: 0.09213628717632327
        thickness: 0.018715553866128453
        pose: {x: -0.09979308872494329, y: -0.09777671744746921, yaw: 0.36985974313678227}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.081374543461953
        size_b: 0.0804211835670322
        thickness: 0.013745640613814322
        pose: {x: 0.02949055618873403, y: -0.0933998950340761, yaw: 2.3896449654107172}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06601671204280557
        size_b: 0.04702349504174745
        thickness: 0.018613257063949385
        pose: {x: 0.15355848398986496, y: 0.004037922856606341, yaw: 1.6807565757315803}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04049905832181441
        size_b: 0.0740784749333887
        thickness: 0.016927440975812343
        pose: {x: 0.10403458535286139, y: -0.04601558495990864, yaw: -1.9230583710496207}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06166603157526422
        size_b: 0.06767408860593069
        thickness: 0.012607769814535718
        pose: {x: -0.0578821098568347, y: 0.10931886289369713, yaw: -2.922410554919156}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04894660576047272
        size_b: 0.09802737032593184
        thickness: 0.015651308330780416
        pose: {x: -0.09606735978309747, y: -0.052420762178055205, yaw: -1.7650730608297165}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04336905011892208
        size_b: 0.09754591544030554
        thickness: 0.015450841857741187
        pose: {x: -0.008696231472928972, y: -0.0908401949300261, yaw: -1.0390398066789088}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07420030942113197
        size_b: 0.07341621069513038
        thickness: 0.013385735773904704
        pose: {x: -0.1442276057728289, y: 0.06884828700316009, yaw: -0.49255211971878987}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041149900129924796
        size_b: 0.08375403614291924
        thickness: 0.01341134762229859
        pose: {x: -0.08229999476427383, y: 0.006160745426604025, yaw: -1.1403093975584637}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09296793570494122
        size_b: 0.07143271331287271
        thickness: 0.018725138850357977
        pose: {x: 0.050996760594471, y: -0.11108768821666357, yaw: 2.2230757616292225}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04625749968349226
        size_b: 0.08844526628555077
        thickness: 0.014448687447829907
        pose: {x: 0.15650524524698242, y: 0.10306611956546927, yaw: -1.792564845763004}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0679007860468977
        size_b: 0.04917003092781205
        thickness: 0.01076971533953984
        pose: {x: 0.005959241407339083, y: 0.008415201152574103, yaw: -1.9897981719095001}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05848815718474573
        size_b: 0.08982391839982667
        thickness: 0.011834682219163489
        pose: {x: 0.1546789557392412, y: -0.08236118481781234, yaw: -0.5614453308479712}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.07091264009975554
        size_b: 0.07176005665562543
        thickness: 0.015938957014143836
        pose: {x: 0.05021697463288399, y: 0.005448913632614155, yaw: -1.278575511814671}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0404041156106234
        size_b: 0.09490160935123451
        thickness: 0.017207661244607396
        pose: {x: 0.029466465613830928, y: -0.11908914207460813, yaw: -0.271479345017696}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05816275136277091
        size_b: 0.07090017468097554
        thickness: 0.012412996613123197
        pose: {x: 0.09842837149146424, y: 0.06447085119547641, yaw: -2.559303361146813}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04232210142288311
        size_b: 0.06869813479754042
        thickness: 0.01781586823287991
        pose: {x: -0.04502212945623735, y: -0.09609531083518139, yaw: -1.3986918997832873}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06052294757686179
        size_b: 0.08108123493615134
        thickness: 0.015855196153572573
        pose: {x: -0.06515139948090025, y: -0.013455240400451651, yaw: 2.2593852751483787}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07945346313395465
        size_b: 0.09663176496099837
        thickness: 0.013780468825166736
        pose: {x: 0.10941318680824771, y: -0.09078838756719934, yaw: 0.48889632288331875}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06577626397964409
        size_b: 0.07985898587288906
        thickness: 0.018001843972315038
        pose: {x: -0.1337381731270638, y: 0.005257909204047423, yaw: -1.2925545114334356}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06551458533205903
        size_b: 0.07666676592293697
        thickness: 0.014517225770361013
        pose: {x: -0.06703323483165427, y: 0.07920975239258984, yaw: 0.6210603444116809}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04352742424296684
        size_b: 0.0730854423328838
        thickness: 0.010762362650299043
        pose: {x: 0.04591372347463818, y: 0.10130614052202938, yaw: 3.1199189072335445}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05184408960822332
        size_b: 0.06547047346515
        thickness: 0.013456455796181632
        pose: {x: -0.1301209059876321, y: 0.0705652347949696, yaw: -0.7490141236408956}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0413254516495334
        size_b: 0.099376765668206
        thickness: 0.018293897870788535
        pose: {x: -0.1416999546036906, y: 0.00048102366549759856, yaw: -3.03150070125371}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09399815904736197
        size_b: 0.057932595671580926
        thickness: 0.016530623717405477
        pose: {x: 0.06831045138909114, y: 0.03211347319351923, yaw: -0.7151081200952638}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07601075867029966
        size_b: 0.06572219916804208
        thickness: 0.016256063524612563
        pose: {x: -0.11484619355249923, y: -0.058985332891560854, yaw: 2.5675040850678137}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06117237519083908
        size_b: 0.06551748306401857
        thickness: 0.01559731244662795
        pose: {x: -0.06524301625179232, y: -0.009299707721361461, yaw: -2.556311221216352}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0666520354428217
        size_b: 0.08446257232342269
        thickness: 0.016986213046546055
        pose: {x: 0.11976086059307625, y: 0.09949498502270374, yaw: 1.684762385070739}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09344622390417309
        size_b: 0.09354759472166124
        thickness: 0.014349811503194768
        pose: {x: 0.08383391515814478, y: -0.0657077281934595, yaw: -1.792416339147239}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05912832995868787
        size_b: 0.0492188885151638
        thickness: 0.011591797215879171
        pose: {x: -0.003647962399511845, y: 0.06671352385733303, yaw: -2.192133539165338}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05413600542616453
        size_b: 0.04177591921474331
        thickness: 0.01659886286381652
        pose: {x: -0.06291590303357658, y: 0.0826061002445247, yaw: 3.102180881225653}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07935532430706393
        size_b: 0.09430992722854699
        thickness: 0.01539035985048436
        pose: {x: 0.04817542889664633, y: -0.04296916052551798, yaw: -0.6101260760388421}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04864357423854893
        size_b: 0.0935387831183151
        thickness: 0.011196438351967746
        pose: {x: 0.14021510875760693, y: -0.026183291267292685, yaw: -2.870948898603354}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06126619623605205
        size_b: 0.04650480504832075
        thickness: 0.019276695088866966
        pose: {x: -0.0991766845245873, y: 0.05136293639122175, yaw: 1.585364876326441}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07842963993719812
        size_b: 0.07068042062377212
        thickness: 0.017718527871628326
        pose: {x: -0.1188406685692533, y: -0.015141326593668625, yaw: -0.7379362207969571}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05356823556665696
        size_b: 0.0479111800175748
        thickness: 0.019422042938084985
        pose: {x: -0.052017323724182996, y: -0.04449956160235452, yaw: 0.03538859039196973}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05226344069797527
        size_b: 0.09644104222035048
        thickness: 0.016522056612142857
        pose: {x: 0.1532655775107026, y: 0.07931749144825614, yaw: -2.879427142730402}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.043325035495024665
        size_b: 0.055303169803596244
        thickness: 0.017883049265830495
        pose: {x: -0.015163534517566024, y: 0.04417009248951584, yaw: -0.07023382010837098}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07976135861535359
        size_b: 0.07546955263499933
        thickness: 0.013398750809625354
        pose: {x: -0.13608797691138394, y: -0.10156723146759772, yaw: -2.226388019771803}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09636877002719989
        size_b: 0.042576566181603
        thickness: 0.014089218784507503
        pose: {x: 0.012626922280179143, y: 0.10743744607022224, yaw: 3.0355035982541922}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.045125323107164966
        size_b: 0.07958079993866524
        thickness: 0.014430707084243974
        pose: {x: 0.011341271698712685, y: 0.021065647082787353, yaw: 2.8566748463973433}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04834330153248787
        size_b: 0.09367744187771472
        thickness: 0.015413646385091833
        pose: {x: -0.10866175676088635, y: -0.10934670623826459, yaw: 1.1815655535326783}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06132472925031457
        size_b: 0.08545869663380812
        thickness: 0.011900926591400617
        pose: {x: 0.11522619910852741, y: 0.03670844994915745, yaw: 2.7951258232120644}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05909849007572053
        size_b: 0.07330895651610475
        thickness: 0.01768325105731844
        pose: {x: -0.10596127389279178, y: -0.035009775739523685, yaw: 1.6073570523651997}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05954680549962312
        size_b: 0.06504208411054634
        thickness: 0.01072516626348563
        pose: {x: -0.130937019465636, y: 0.04680346934454105, yaw: 2.964842815783096}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06103572245672115
        size_b: 0.05678851644437047
        thickness: 0.013207045643955686
        pose: {x: 0.07469363279037608, y: 0.10237538042371777, yaw: 1.6701179808296098}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05478809309453471
        size_b: 0.06026011232892557
        thickness: 0.01991855821912578
        pose: {x: -0.009677651186971115, y: -0.050958228874980874, yaw: 1.242325839822282}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07253253709943613
        size_b: 0.09263296957644021
        thickness: 0.019173861734617097
        pose: {x: 0.1156825572362554, y: -0.0663756052962364, yaw: 2.327431653450387}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.046752449821807596
        size_b: 0.04279692992884861
        thickness: 0.017532677106430486
        pose: {x: -0.06839464641921635, y: 0.026909655098161678, yaw: 2.138398643316008}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.09620315067887354
        size_b: 0.05379444162913351
        thickness: 0.014166404770357006
        pose: {x: -0.030007258477245308, y: -0.0884672245793701, yaw: 0.41456659938684526}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.049904073221808266
        size_b: 0.06372309581375364
        thickness: 0.015123219492682244
        pose: {x: -0.04342949977791152, y: -0.008199331051261027, yaw: 2.222739859803897}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04639115286836407
        size_b: 0.08343918319011448
        thickness: 0.013678749275265798
        pose: {x: -0.148247721440351, y: 0.012157642285229558, yaw: -2.137455236282297}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0541178052948241
        size_b: 0.08382646499413088
        thickness: 0.017930507179669153
        pose: {x: -0.1462604695969273, y: -0.06589304682200496, yaw: -2.5657681547088838}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07006938449125923
        size_b: 0.05976414017594752
        thickness: 0.019735274722574837
        pose: {x: -0.08218017948060144, y: 0.07042515223542578, yaw: -1.2058076013384604}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05789211206490759
        size_b: 0.07040917685203696
        thickness: 0.015044917501979673
        pose: {x: 0.1333999058415429, y: 0.06724692029650128, yaw: -0.16301766984629174}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.09186585880347199
        size_b: 0.07724843994790588
        thickness: 0.014488106208896515
        pose: {x: 0.08425265711957378, y: -0.05335985795057761, yaw: -2.0498738626968365}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04505077531885808
        size_b: 0.04183543290481235
        thickness: 0.014932495584468538
        pose: {x: 0.0710984457209222, y: 0.11932045991491752, yaw: 2.065904172536876}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07230737018219102
        size_b: 0.04103696634690364
        thickness: 0.01169660041705259
        pose: {x: 0.012812160566698622, y: 0.04924836265453672, yaw: -1.010812166772141}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08312294803086534
        size_b: 0.05494556599819708
        thickness: 0.011034659215025515
        pose: {x: -0.06280049783290054, y: 0.077787275603904, yaw: 1.903304399111608}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04243772084551493
        size_b: 0.07781299415324393
        thickness: 0.011148132159629853
        pose: {x: -0.0915467627411603, y: -0.07289279333072188, yaw: -0.5092732614033557}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04639853424890057
        size_b: 0.0680494181459913
        thickness: 0.018132469636487878
        pose: {x: 0.06937896958960602, y: 0.09511342585782029, yaw: -1.1386782147881322}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.045679567874229755
        size_b: 0.09104794934809243
        thickness: 0.01364071945557672
        pose: {x: -0.1145353471499413, y: 0.02482244142110021, yaw: -2.898396501904495}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09982761812490448
        size_b: 0.09835287981952975
        thickness: 0.017001710989298337
        pose: {x: 0.13649011280447956, y: 0.01919733897843745, yaw: 2.8373982776029836}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.08197558458967788
        size_b: 0.0864562907596027
        thickness: 0.014015251734609435
        pose: {x: 0.0023174296098170677, y: -0.057284476959120756, yaw: -0.835282776991285}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05044358337606675
        size_b: 0.06545411618492505
        thickness: 0.017534742787891362
        pose: {x: -0.042306505680537176, y: -0.09616656586049363, yaw: 0.242294824563845}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04004081048772025
        size_b: 0.09878642300465004
        thickness: 0.014668888178456872
        pose: {x: -0.15386755520758, y: -0.10277680618749548, yaw: 2.441169672465434}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0744405465370095
        size_b: 0.0662469275154523
        thickness: 0.01361591803031753
        pose: {x: 0.02257494934453025, y: 0.039434873522560976, yaw: -1.562538282229049}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05546909189306327
        size_b: 0.06501538512407758
        thickness: 0.016201509933141664
        pose: {x: 0.10778937126411361, y: -0.086021952825075, yaw: 2.849003443390453}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04223759329368496
        size_b: 0.064987503796689
        thickness: 0.015412208902190264
        pose: {x: -0.0012170511559901342, y: 0.04142802773162965, yaw: -0.21651047482472485}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09506161683668543
        size_b: 0.058859774648964844
        thickness: 0.014253944968075728
        pose: {x: 0.05961597914714012, y: -0.010921069850328646, yaw: -2.246108452017559}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07055759210094942
        size_b: 0.07412577953446511
        thickness: 0.014547701641740875
        pose: {x: -0.10156905415102832, y: -0.026991425537217326, yaw: 0.39229918181005896}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08010204916254793
        size_b: 0.07058942349076824
        thickness: 0.010460438919090011
        pose: {x: -0.09713626314017185, y: 0.10989840450467364, yaw: -1.6902225387789844}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.054298432922745055
        size_b: 0.061028394837670835
        thickness: 0.013946580483651992
        pose: {x: 0.03581210526969719, y: -0.10223727469963292, yaw: -1.9989259006713347}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07423590502606478
        size_b: 0.043393455245318666
        thickness: 0.01919500239903709
        pose: {x: -0.0934090012009637, y: -0.09265983226492899, yaw: 2.561776524904534}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08953679687302177
        size_b: 0.09591570773829959
        thickness: 0.01798329488108158
        pose: {x: 0.10913692567748848, y: 0.07010288091007003, yaw: 0.44387869218430875}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04140730043456569
        size_b: 0.05605896198529525
        thickness: 0.013983632082484699
        pose: {x: -0.005783266907340101, y: 0.10811703509081647, yaw: -1.4958186576427834}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06901492344603213
        size_b: 0.050038039889835705
        thickness: 0.01530204394913459
        pose: {x: -0.035729479216833754, y: -0.09814226541476628, yaw: 2.237965786516905}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.042359755498005906
        size_b: 0.04228243606453326
        thickness: 0.016630103403855272
        pose: {x: -0.1437042471746668, y: -0.0227950434820946, yaw: 2.6665821881971334}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04104173066193986
        size_b: 0.055282953775097045
        thickness: 0.016090892685464903
        pose: {x: -0.09419657032005714, y: 0.09779261920545534, yaw: 1.2005861710957149}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08823471996614551
        size_b: 0.04067347042776048
        thickness: 0.016962570651970325
        pose: {x: -0.008113358424489708, y: 0.10297461982708314, yaw: 3.069968983152144}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05966977462511954
        size_b: 0.05954363054419111
        thickness: 0.015161873006679722
        pose: {x: -0.11450082961578044, y: 0.02199704959344978, yaw: -2.6742495791947403}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07155848844069079
        size_b: 0.09609119370431604
        thickness: 0.01768469731461622
        pose: {x: 0.08953161891276476, y: -0.08373443031974637, yaw: -3.071449717289651}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08325772277464688
        size_b: 0.0742029490338851
        thickness: 0.017337524811657245
        pose: {x: 0.10812752148924867, y: 0.034959621121307044, yaw: -0.24291745313695623}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05220405780206398
        size_b: 0.06562045160127253
        thickness: 0.018719105021947548
        pose: {x: -0.10585163491013629, y: -0.09933022849579043, yaw: -0.11912560820613027}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0751913595710989
        size_b: 0.08680770630727275
        thickness: 0.015045481383326821
        pose: {x: -0.01986714794054531, y: 0.017443096459739016, yaw: 2.6264660769755324}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04565544066528626
        size_b: 0.04105301778753006
        thickness: 0.019428865311476133
        pose: {x: -0.05617619251469906, y: 0.07588113314928899, yaw: -0.5873767028739776}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08681689753473396
        size_b: 0.09684733466264128
        thickness: 0.01161545284546268
        pose: {x: -0.04675724360881425, y: -0.06591467037701712, yaw: 0.7387108152866584}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04488387001957349
        size_b: 0.09222383792566041
        thickness: 0.011812004878690134
        pose: {x: 0.08760328182138141, y: -0.030882413498012448, yaw: 0.14878757446257174}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.065009735170688
        size_b: 0.04806915781439256
        thickness: 0.018179599865786558
        pose: {x: -0.12392740831171772, y: 0.04157917297649183, yaw: -0.11530161495713687}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04764624627208431
        size_b: 0.08495551009311064
        thickness: 0.019784345029232354
        pose: {x: -0.14421743831112377, y: 0.09652665220469162, yaw: -0.19371960977966074}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.055499191011183384
        size_b: 0.048893344523034094
        thickness: 0.01598275078732339
        pose: {x: 0.06097526711056023, y: -0.09379629922476998, yaw: -0.4599888014647786}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08847458982549254
        size_b: 0.08905905697913971
        thickness: 0.018880649729549788
        pose: {x: 0.10750285141163421, y: 0.09471899004915565, yaw: -2.6175641749108713}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08781943696195259
        size_b: 0.0922207664656142
        thickness: 0.014238891669214063
        pose: {x: 0.02356002712703148, y: 0.024056672327252476, yaw: 0.6041236279672759}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04983402894346409
        size_b: 0.06566927769642668
        thickness: 0.010629778130497656
        pose: {x: -0.11641569211082149, y: -0.09031829863241517, yaw: 0.39733249194209064}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07417866458924396
        size_b: 0.05195405705756457
        thickness: 0.017239319682033367
        pose: {x: 0.00010027600528092484, y: -0.08588296352282214, yaw: -0.19793773072992238}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05174452891341352
        size_b: 0.04214965294681117
        thickness: 0.013888891887434354
        pose: {x: -0.10853042234137227, y: -0.11405769388693301, yaw: -1.7126820365744138}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0827847273286404
        size_b: 0.072031658087506
        thickness: 0.014290603429735739
        pose: {x: 0.09101948579825589, y: 0.06273451692282059, yaw: -2.4851762159176514}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0562858552873297
        size_b: 0.06050395397080719
        thickness: 0.0160367018177977
        pose: {x: -0.07012258950956181, y: 0.08973790379692448, yaw: -0.1276782332661699}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09957597613723515
        size_b: 0.04846920205259208
        thickness: 0.017929593225566788
        pose: {x: 0.018531155808076627, y: 0.03594516559283881, yaw: 1.843153250506571}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06983616687054592
        size_b: 0.055396424768307084
        thickness: 0.010898731733006406
        pose: {x: -0.03624306187611681, y: -0.010199920356693482, yaw: 2.129438728755841}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09685670724170971
        size_b: 0.08093048753534315
        thickness: 0.018988949505636732
        pose: {x: 0.11062929036057043, y: -0.07239573278675593, yaw: -2.8080316566075307}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06618386838104391
        size_b: 0.056997181208676945
        thickness: 0.010146727041299139
        pose: {x: -0.1264316324669327, y: 0.0575513422898381, yaw: -2.809019521069258}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.0698777347207721
        size_b: 0.06482226378872945
        thickness: 0.016270322237906643
        pose: {x: -0.11376226447985215, y: -0.018664321107570284, yaw: -0.7052864296029617}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05393519035574707
        size_b: 0.09778497791389747
        thickness: 0.019699199391618988
        pose: {x: -0.08184318530860331, y: 0.045250807875620525, yaw: -0.9854396108952153}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.044937417279386604
        size_b: 0.06738789055418722
        thickness: 0.01453340927480766
        pose: {x: 0.11266784120321902, y: -0.08506552394781505, yaw: -1.4701752138310413}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04694842234186498
        size_b: 0.08162849478348808
        thickness: 0.01632805178704754
        pose: {x: -0.052598822667026035, y: -0.10372539025510061, yaw: -2.8453126972976324}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06317642918549471
        size_b: 0.048473746564670704
        thickness: 0.012544301162397428
        pose: {x: 0.014848874201847023, y: 0.007973212307008398, yaw: -0.9887338892243527}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07006550665797202
        size_b: 0.06588086439256222
        thickness: 0.013099346183168634
        pose: {x: -0.12636875471213024, y: -0.07015953194780862, yaw: 1.2246476374631605}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0709552238980938
        size_b: 0.07252745495830604
        thickness: 0.012578210968851134
        pose: {x: 0.032567440806970965, y: -0.07842841080828271, yaw: 1.971439882033387}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07843999231879628
        size_b: 0.052225886752700526
        thickness: 0.01460465471234903
        pose: {x: 0.03783676571253736, y: 0.08352653712254784, yaw: 1.0721324156515655}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08235056729423493
        size_b: 0.06638470670750983
        thickness: 0.013940327421725109
        pose: {x: 0.12228313494607237, y: -0.016969284253596797, yaw: -2.0580266832434804}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.050285545681133706
        size_b: 0.07596171475418635
        thickness: 0.016415719562851438
        pose: {x: -0.047693544663712034, y: -0.02810276799719086, yaw: -2.4681663920031816}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04141684123369541
        size_b: 0.05117388547536376
        thickness: 0.018648687401982042
        pose: {x: -0.14433834331086806, y: -0.10365947241027676, yaw: -0.7224421758213877}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09730156628619845
        size_b: 0.06569967013388318
        thickness: 0.012650675419072442
        pose: {x: -0.09907686902844837, y: 0.017768893893705978, yaw: 2.6506670487774935}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04055369457111179
        size_b: 0.09992027412907492
        thickness: 0.017813594166300423
        pose: {x: 0.05095951616282035, y: 0.08473096517177581, yaw: -0.35914033493766073}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05221314179882441
        size_b: 0.061229727002628936
        thickness: 0.013813051178968897
        pose: {x: 0.12266451091425509, y: -0.07611801148491044, yaw: -2.8268638983399454}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.051439207661793974
        size_b: 0.058303837564878475
        thickness: 0.010182420006492046
        pose: {x: 0.0743233896642985, y: 0.025030445472053964, yaw: 0.18935729002837665}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05317525517504997
        size_b: 0.0460965618253165
        thickness: 0.01874773422684869
        pose: {x: -0.025414032682046978, y: -0.06802872610089009, yaw: 2.036898803612674}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06711634778479972
        size_b: 0.05516777914371236
        thickness: 0.013475261667805657
        pose: {x: -0.0433261599493098, y: 0.08991907525863616, yaw: -3.1209561538936934}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.045474190338239365
        size_b: 0.04119556864562782
        thickness: 0.010701595289419958
        pose: {x: -0.09326712670958037, y: -0.10554246574618559, yaw: -1.4439487753885656}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04099629380762289
        size_b: 0.046952083559738025
        thickness: 0.018126946371435634
        pose: {x: 0.01789460693171252, y: 0.027641483436787934, yaw: -2.736585773879872}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.053213739274806056
        size_b: 0.04627984048510871
        thickness: 0.01955709103270858
        pose: {x: 0.024350883161976644, y: 0.09875517300313469, yaw: -1.1726203054866906}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.050645512784368726
        size_b: 0.04986027454714895
        thickness: 0.012575172225572804
        pose: {x: -0.14574651427466054, y: -0.021085609550387324, yaw: 1.8362432167516278}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.055577062761319435
        size_b: 0.06190769329797179
        thickness: 0.011897098708504823
        pose: {x: 0.050279813033617005, y: -0.03870471326560043, yaw: 0.24926371319262053}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06062628753355934
        size_b: 0.0692044795127668
        thickness: 0.017121895501201086
        pose: {x: 0.12336737843372345, y: -0.059196530995681576, yaw: -1.7777560205369372}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.055185544082876334
        size_b: 0.08101811500439887
        thickness: 0.016601596813247924
        pose: {x: -0.12131946743374171, y: 0.06797622637952683, yaw: -0.7518917207408649}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06400816329545908
        size_b: 0.04463380269212668
        thickness: 0.01448158977031348
        pose: {x: -0.07766299305285962, y: -0.06679219775652198, yaw: -2.885360160421347}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.041557890182182075
        size_b: 0.09269000445740602
        thickness: 0.012341214566996614
        pose: {x: -0.1324123990255803, y: -0.09870527680325075, yaw: -1.1853715005389658}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08142980702613208
        size_b: 0.05349488496868318
        thickness: 0.01738754488741975
        pose: {x: 0.12231291784456302, y: 0.01897731814782186, yaw: -2.26904713772514}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04876359199611519
        size_b: 0.06776823205329953
        thickness: 0.010848515092293683
        pose: {x: 0.11478942400210759, y: 0.0996472088860525, yaw: -0.8158872952647074}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04628933142300874
        size_b: 0.09549822874334973
        thickness: 0.013803347872581776
        pose: {x: -0.14299630564760452, y: -0.05894219702207436, yaw: 2.255047985908556}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.046056853561762756
        size_b: 0.09039075904114795
        thickness: 0.014494621486874092
        pose: {x: -0.12821855178221064, y: 0.07719284271622581, yaw: -1.1610796538180612}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06105021459902982
        size_b: 0.04987372948226962
        thickness: 0.01344389285673852
        pose: {x: -0.08476935372185164, y: -0.039827498599676284, yaw: 1.9663060579652054}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0673045861365616
        size_b: 0.05902727251742873
        thickness: 0.011932990847143495
        pose: {x: 0.1396183157481445, y: -0.08161946929440624, yaw: 0.743811180200201}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04121468354004349
        size_b: 0.08015254547912873
        thickness: 0.012422993657711169
        pose: {x: -0.0790886448142461, y: -0.1071533032207864, yaw: 0.055470184616615015}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06633857018487542
        size_b: 0.08982717157576328
        thickness: 0.01208799081859088
        pose: {x: 0.09556375614427834, y: 0.07525073081580425, yaw: -0.43190613075287265}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0649248109892415
        size_b: 0.05853124930042637
        thickness: 0.015501949366749455
        pose: {x: 0.028078832598798092, y: -0.041295550977499554, yaw: -0.48539135487059415}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09812970332845622
        size_b: 0.08769822169819305
        thickness: 0.01060605534768876
        pose: {x: 0.12129741758222187, y: 0.008311189981731748, yaw: 1.5705206291708915}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.09402151603584366
        size_b: 0.09109583741594902
        thickness: 0.011996524812231162
        pose: {x: -0.05517117920416688, y: 0.03026656887816276, yaw: 0.6900024387697621}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.04445747039956738
        size_b: 0.05359453327557344
        thickness: 0.01166287874086024
        pose: {x: -0.142495054579559, y: 0.03329055890862792, yaw: 2.6572835866762636}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.058591861499247125
        size_b: 0.09944792181163527
        thickness: 0.012501644125312605
        pose: {x: 0.12030929720242714, y: 0.055791348536493146, yaw: 0.4852008253589908}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06173345430777597
        size_b: 0.06944066286369838
        thickness: 0.011459955703960722
        pose: {x: 0.13438744125990934, y: -0.05731451949060977, yaw: 0.17143835484204928}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07440185961940951
        size_b: 0.06634071958645335
        thickness: 0.01695006089155862
        pose: {x: -0.035801108614043176, y: 0.024843516954561995, yaw: 0.04899413168665534}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09312770528259644
        size_b: 0.07113081788018527
        thickness: 0.01456643967387999
        pose: {x: -0.07477552029716426, y: -0.07489344862042567, yaw: -0.3909903497430931}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09975114587699513
        size_b: 0.062058885886570214
        thickness: 0.016283289638288435
        pose: {x: 0.055517764937754566, y: -0.05423274920927311, yaw: 1.432040624353573}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.044601827781860295
        size_b: 0.09167368972131335
        thickness: 0.0151906821769437
        pose: {x: -0.15966868517747915, y: -0.059558133138695485, yaw: -2.5746559567656178}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060720489979742914
        size_b: 0.06446709623699186
        thickness: 0.015387753384872648
        pose: {x: 0.06974790079899798, y: 0.052302051209473954, yaw: -0.42957814803288663}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.040290499370299326
        size_b: 0.06261322511700093
        thickness: 0.016635370628141695
        pose: {x: -0.0906613434806846, y: 0.08041067010564149, yaw: 1.015291225202425}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04029004020230811
        size_b: 0.04662798868663272
        thickness: 0.011943432688522054
        pose: {x: 0.10169681561989116, y: 0.01160509766985346, yaw: 1.3335081766147008}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.059280117613349614
        size_b: 0.060705595564729875
        thickness: 0.019741065768390367
        pose: {x: -0.135094480662894, y: -0.08393801525625293, yaw: -2.271280581047166}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05535764560025866
        size_b: 0.06082074863810504
        thickness: 0.016418912321011496
        pose: {x: -0.07248886895772114, y: -0.09160704734967895, yaw: 0.965476119368553}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.044123412700362685
        size_b: 0.04677573867169538
        thickness: 0.018510155438405403
        pose: {x: 0.15255997116225914, y: 0.11320008674560522, yaw: 1.3855358606207675}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07266309898978396
        size_b: 0.09497989442231591
        thickness: 0.014905171602502366
        pose: {x: -0.05273412277495265, y: 0.05492373701779263, yaw: -0.8093604680176751}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04885756406305655
        size_b: 0.08472311772767813
        thickness: 0.01233289532705634
        pose: {x: 0.07598465515336314, y: -0.10970252194964822, yaw: 2.6254923996599784}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08164014804277453
        size_b: 0.04095177513515041
        thickness: 0.01944802567952978
        pose: {x: -0.13981629290271788, y: 0.017764166236685558, yaw: 0.7833836076254341}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07897811918996889
        size_b: 0.0596231369303901
        thickness: 0.014924206541676829
        pose: {x: 0.04516092074349587, y: 0.07185706354870713, yaw: -1.575959214825899}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07961536132331132
        size_b: 0.06469640511928733
        thickness: 0.015412493850138792
        pose: {x: 0.03344415835396197, y: -0.039472918148092895, yaw: -0.9555832901707819}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.04411198714101031
        size_b: 0.0919278538346571
        thickness: 0.01586627490121277
        pose: {x: -0.0551843719911156, y: 0.07508190463916312, yaw: -1.2696585909447264}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046841701346177024
        size_b: 0.08810362898882569
        thickness: 0.017965374301235
        pose: {x: -0.14187153190027357, y: -0.08626106092532945, yaw: 2.513125378763969}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06431647312577758
        size_b: 0.0634867943619023
        thickness: 0.01459501100357382
        pose: {x: 0.0031471800532617833, y: -0.09224703455367472, yaw: 1.6521394723079466}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.052819876957346135
        size_b: 0.06711412514373365
        thickness: 0.012465871403271355
        pose: {x: 0.12806782974924577, y: 0.0568864934409358, yaw: -1.3163357124034833}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06971578723945757
        size_b: 0.05759926662948361
        thickness: 0.01045134185856203
        pose: {x: 0.10329080732879445, y: -0.07432231521383323, yaw: 2.937589347810901}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08924914508961149
        size_b: 0.04180529961492124
        thickness: 0.012416347365621588
        pose: {x: -0.0975765357588955, y: 0.10221430225734199, yaw: -2.9677563628717967}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05309174060712193
        size_b: 0.08942492289276863
        thickness: 0.012015093082075056
        pose: {x: -0.13593904176442909, y: 0.03990808109575536, yaw: -2.6005622684117142}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07298229390267993
        size_b: 0.07022656091912856
        thickness: 0.01709551130964378
        pose: {x: 0.03858261974931976, y: 0.05950915759852199, yaw: 2.574239682990971}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0727010850157713
        size_b: 0.09431442026531625
        thickness: 0.014090157505141265
        pose: {x: -0.07775594554421729, y: -0.03480128925847423, yaw: -0.49267783181641933}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08267545894806769
        size_b: 0.06543756462877262
        thickness: 0.012072385999115679
        pose: {x: 0.12562706116704073, y: 0.055406714370561966, yaw: -2.087090173812517}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04881144627936199
        size_b: 0.06604451934874614
        thickness: 0.014775399156353664
        pose: {x: 0.04545782741929186, y: 0.0407995539146864, yaw: 1.8531013717949856}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07961620003260617
        size_b: 0.07053076695542412
        thickness: 0.014841202020393263
        pose: {x: -0.127226146656917, y: 0.04858404336701769, yaw: 2.5162607225987674}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08966657019828334
        size_b: 0.04560152060507379
        thickness: 0.016503438932463473
        pose: {x: 0.1240389858027128, y: -0.09192434396228513, yaw: 0.8201259588952832}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05391001898358223
        size_b: 0.08756850862361684
        thickness: 0.01631658154690457
        pose: {x: -0.11597830879496729, y: -0.027468581543065515, yaw: 2.447233416664676}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07690825394715665
        size_b: 0.09768589017941917
        thickness: 0.018386032312558163
        pose: {x: 0.0534484535345196, y: -0.028396050840193934, yaw: -1.2417486756878133}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.056683994233840976
        size_b: 0.08792964272170115
        thickness: 0.011456671313008706
        pose: {x: -0.1331831088752865, y: -0.10020599299444088, yaw: 2.32370964546746}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06633082904560852
        size_b: 0.08780547741002238
        thickness: 0.017949701692069026
        pose: {x: -0.03320695385527528, y: -0.032647398393151686, yaw: 1.2239970949610282}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.043601439025482254
        size_b: 0.09420575558855046
        thickness: 0.0193718148705994
        pose: {x: 0.05496607836033737, y: 0.11559103315492936, yaw: -2.7245962317597847}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07637225099337794
        size_b: 0.06077079386543364
        thickness: 0.01316329202963564
        pose: {x: -0.07619762699341082, y: 0.027854927452711342, yaw: -0.6466688144271888}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08274891751368774
        size_b: 0.08768309650547643
        thickness: 0.015735818680947797
        pose: {x: 0.06584491817847041, y: -0.05667687202971182, yaw: -0.143252501970498}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04775204141536938
        size_b: 0.08662264657604593
        thickness: 0.011028765330296104
        pose: {x: -0.1287937967657933, y: 0.06955201588107895, yaw: 1.8089691879214689}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08990709926721493
        size_b: 0.06193595131480857
        thickness: 0.012106276588635471
        pose: {x: -0.12741083611478873, y: -0.03564170463437655, yaw: -0.16241642740549445}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046339390870043705
        size_b: 0.07210809107436089
        thickness: 0.012067456109673969
        pose: {x: -0.004695650451570638, y: -0.016701115848741635, yaw: -2.1587157450473224}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04346673271317881
        size_b: 0.07013457448471301
        thickness: 0.01119058962022007
        pose: {x: -0.0008403635164842271, y: 0.05834281725077414, yaw: 1.4375289851003483}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0754507047024734
        size_b: 0.08575451585712696
        thickness: 0.012969546492686095
        pose: {x: 0.11837140182819053, y: 0.07879150313902009, yaw: 1.9361139170736577}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04442565032036915
        size_b: 0.09243783910749845
        thickness: 0.017419488583880476
        pose: {x: -0.009715694993907564, y: -0.07423137565320068, yaw: -0.7233880382645883}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.043393902544733076
        size_b: 0.07225102767731667
        thickness: 0.017563123330603808
        pose: {x: 0.12870566296313593, y: -0.01197647410854455, yaw: -2.401371021990572}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.054858192468464816
        size_b: 0.054890251273913365
        thickness: 0.01022638100432891
        pose: {x: -0.0704913974898465, y: -0.08599063508035566, yaw: -1.962220622447706}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.056487160799704415
        size_b: 0.08002897290961267
        thickness: 0.015312431787323454
        pose: {x: -0.0027052635683118276, y: -0.08639917483699149, yaw: 1.1921203458658578}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09678459273855418
        size_b: 0.047098429828390194
        thickness: 0.012515596442168824
        pose: {x: 0.025425578049223463, y: -0.010283079487563712, yaw: -2.0171625268796585}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.045597008841338355
        size_b: 0.06356901775696952
        thickness: 0.015833762560874546
        pose: {x: 0.032068864438376865, y: 0.0772969188986691, yaw: -2.463047306495935}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07963881064230571
        size_b: 0.08883151365652261
        thickness: 0.016766012756083765
        pose: {x: -0.033374523736959594, y: 0.07673906316104195, yaw: -0.5359816599618985}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08920022191356397
        size_b: 0.07289871709683142
        thickness: 0.011752465400925324
        pose: {x: 0.1346291879694205, y: 0.058967053123871904, yaw: 3.1117265367960076}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06225633126858097
        size_b: 0.07500572234243287
        thickness: 0.01982314231688844
        pose: {x: -0.12121492027862418, y: -0.04882109249924313, yaw: 2.3072721123618}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08966811775415631
        size_b: 0.08930521130180952
        thickness: 0.015288596945207834
        pose: {x: -0.11405218829609283, y: 0.027189699752302898, yaw: 1.8920278491102698}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06803905680800404
        size_b: 0.0868279407889862
        thickness: 0.013651668516344093
        pose: {x: 0.11065401396928401, y: -0.08253791794204934, yaw: -1.6738635089023333}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.09392726296411703
        size_b: 0.048349911800950135
        thickness: 0.015105512940149115
        pose: {x: 0.024992326804450238, y: -0.08630684774239958, yaw: -2.157335013408267}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06076883196914752
        size_b: 0.059088384810262407
        thickness: 0.013235443750332521
        pose: {x: 0.1461304221078922, y: 0.08749002705629505, yaw: -2.8130194504302284}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04278741379755527
        size_b: 0.07682299499440766
        thickness: 0.01709373556770025
        pose: {x: -0.09415362697207598, y: 0.04145344040449972, yaw: -2.8795064412564066}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09113427692864708
        size_b: 0.045960004942399824
        thickness: 0.018367068150873828
        pose: {x: -0.0428173707516519, y: -0.0392720817983704, yaw: 1.4922595144301294}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05292707655554578
        size_b: 0.05516661494055464
        thickness: 0.018273911850239598
        pose: {x: -0.115140912894148, y: -0.06278187750422093, yaw: 2.1016849276488827}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08224024976376001
        size_b: 0.0808490348159968
        thickness: 0.014543139529074989
        pose: {x: -0.04913791345810825, y: 0.10523416311648962, yaw: 1.0407918448580897}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04716736121823906
        size_b: 0.08170222150776237
        thickness: 0.01826115666120362
        pose: {x: -0.007877425157844925, y: 0.062267914406240965, yaw: -0.6435319003393274}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.09781947743068606
        size_b: 0.08044518606160603
        thickness: 0.012694900450803945
        pose: {x: 0.11428258851125397, y: -0.013171739911756936, yaw: 0.9865463334415292}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04443928663088659
        size_b: 0.05191159126057557
        thickness: 0.013277452312470581
        pose: {x: -0.14390707442308293, y: 0.09550063885651566, yaw: -2.4517538468774815}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04226285323381513
        size_b: 0.05105294116423806
        thickness: 0.013289836410723734
        pose: {x: -0.07142153636051245, y: -0.10861019422603935, yaw: 1.8490352763602438}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.0412188517850926
        size_b: 0.08354377018399799
        thickness: 0.016358499652251685
        pose: {x: -0.1451487489808665, y: -0.11321661293604014, yaw: 1.3022151227009333}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04402029871812208
        size_b: 0.07815305418511304
        thickness: 0.016055336119580148
        pose: {x: -0.06172946201122333, y: 0.028486431882681518, yaw: -3.0566911363778404}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04479928835629992
        size_b: 0.061630785708401456
        thickness: 0.014046673797688765
        pose: {x: 0.10478162738873006, y: -0.09736453036614863, yaw: 1.443102449568439}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09011412108178626
        size_b: 0.0823852905853665
        thickness: 0.013797620234251379
        pose: {x: 0.052079307079112624, y: -0.05266531609060307, yaw: 0.3136005460076223}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07216855590893154
        size_b: 0.04338466335508846
        thickness: 0.018362192467374083
        pose: {x: 0.1069344021366975, y: 0.09473103344753755, yaw: -0.7418684400150388}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04787099674005103
        size_b: 0.07139953824976708
        thickness: 0.01051948819526876
        pose: {x: -0.14470609232919368, y: -0.03875032525712979, yaw: -3.0354036662123813}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06496891344071912
        size_b: 0.07005349187649013
        thickness: 0.011652807454549238
        pose: {x: 0.029379204478095555, y: 0.09274346803605438, yaw: 3.111508221103257}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05043364047635958
        size_b: 0.07960903846042527
        thickness: 0.012074852842507536
        pose: {x: -0.10360761166164076, y: 0.09085016777059454, yaw: -1.9127575582711358}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05927812937601733
        size_b: 0.09041230532131697
        thickness: 0.015582803173585534
        pose: {x: 0.09952297236839283, y: -0.09224147160711413, yaw: 0.9343019268570023}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0506258789666961
        size_b: 0.04807982071209516
        thickness: 0.013694397550914105
        pose: {x: -0.12808632164790087, y: -0.10978333402864988, yaw: -1.47574360886939}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05945875454932763
        size_b: 0.07477576998373034
        thickness: 0.01799782224697967
        pose: {x: 0.10997630273587486, y: 0.07255318144286937, yaw: -2.52328691514517}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05781188895255218
        size_b: 0.04731376657259294
        thickness: 0.012765801952511023
        pose: {x: -0.056029842555281456, y: -0.1033993523191786, yaw: -0.4647939223277948}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.054779407660406114
        size_b: 0.09131471488523746
        thickness: 0.010915080240436264
        pose: {x: -0.03647548757678809, y: 0.06460599957856578, yaw: 2.8075592890416}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0711445864441975
        size_b: 0.07967534634925269
        thickness: 0.019240365462917096
        pose: {x: 0.051039267074967976, y: 0.02692805334607784, yaw: 2.2519747863834016}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09490278118822822
        size_b: 0.0980502115608197
        thickness: 0.010839515233688167
        pose: {x: -0.11777906469956453, y: 0.017155526348142935, yaw: -0.1865529484909425}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0575049828717744
        size_b: 0.06487611869156297
        thickness: 0.01028192804848511
        pose: {x: 0.022288458085480134, y: -0.08501714501069077, yaw: 0.08171898262688426}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.050212451731263055
        size_b: 0.09930935406290184
        thickness: 0.01434725787853127
        pose: {x: -0.021814074078446488, y: -0.05175513380721489, yaw: 0.8686512367503623}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.0625158959453399
        size_b: 0.060704393431306354
        thickness: 0.016123957135119882
        pose: {x: 0.08969472276238713, y: 0.009215781464053802, yaw: -2.4065812360341017}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07949125600429247
        size_b: 0.05779058078182178
        thickness: 0.017046296298237656
        pose: {x: 0.06259920970730412, y: 0.08915594662856363, yaw: 3.127221021302221}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08217266617341248
        size_b: 0.05308632472152636
        thickness: 0.013596599106206472
        pose: {x: 0.0450530236006996, y: -0.08092121923878759, yaw: 2.0649996693255694}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09298564483790123
        size_b: 0.04821517221051143
        thickness: 0.017220828980160557
        pose: {x: 0.10757404553138941, y: -0.06183463364505594, yaw: 1.3279911170996144}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04774138399224789
        size_b: 0.08526739667960626
        thickness: 0.01994065510704686
        pose: {x: -0.02645978648603281, y: 0.040365271960692034, yaw: -2.9944748558574}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04362290560332044
        size_b: 0.05278601317066334
        thickness: 0.018444601708760673
        pose: {x: 0.1224277544779048, y: 0.05287740950545275, yaw: 2.0789129311550854}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04172506395166531
        size_b: 0.08917133002735599
        thickness: 0.018173966583074297
        pose: {x: -0.10848866219570522, y: -0.04753251607408834, yaw: -2.3288138088137}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05815971936120862
        size_b: 0.05928748516751502
        thickness: 0.016116425951296812
        pose: {x: -0.022900074002432713, y: -0.10744755413018868, yaw: -2.304426873881865}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04336571131537439
        size_b: 0.09736745840576758
        thickness: 0.012810438385226707
        pose: {x: -0.09419745013609525, y: 0.019384474119295336, yaw: 1.078022468873967}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07540721860777203
        size_b: 0.06565259857391262
        thickness: 0.01629485086253981
        pose: {x: -0.09602933971755814, y: -0.03399589312796342, yaw: -0.03463125731939298}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.059975661397146315
        size_b: 0.08212264385362367
        thickness: 0.015107440767834698
        pose: {x: -0.07418618674738744, y: 0.055828147289123775, yaw: -0.2691316928375067}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06282212125139042
        size_b: 0.09375585119651705
        thickness: 0.01046051783484753
        pose: {x: -0.13352193003690144, y: 0.09716378035284351, yaw: 2.5084437545033413}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05319273690869764
        size_b: 0.08555800541746983
        thickness: 0.010888106627845617
        pose: {x: 0.019803903295016412, y: 0.017332416343604357, yaw: 0.5682955895536606}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08121730945844385
        size_b: 0.04809074556839823
        thickness: 0.01566532151690741
        pose: {x: 0.14539483880736218, y: -0.042569148073779706, yaw: -0.6595000936729813}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06622897625693736
        size_b: 0.0738117281189256
        thickness: 0.010202774497412321
        pose: {x: 0.013876006871685803, y: 0.09484525149323392, yaw: -2.8083335921869717}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.049493287655781246
        size_b: 0.042742013438971715
        thickness: 0.011048031677464964
        pose: {x: 0.08247470542928312, y: -0.08880055266853204, yaw: 0.275002925790667}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053701387104625666
        size_b: 0.043330133252598275
        thickness: 0.014687026890635113
        pose: {x: 0.07923958055553329, y: 0.04176934927379061, yaw: -0.4535754760515105}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09636699139938479
        size_b: 0.08810172465564112
        thickness: 0.013365600765421752
        pose: {x: -0.012193297475127984, y: -0.04773999426212337, yaw: -1.5730565323122414}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.04034150667304538
        size_b: 0.09599796997214596
        thickness: 0.01601355918559547
        pose: {x: 0.08976830231357555, y: -0.06360170770481015, yaw: 2.4588029488365564}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0754304551511069
        size_b: 0.09139180626219894
        thickness: 0.012411147155073002
        pose: {x: -0.09321014275902417, y: 0.10079275917945521, yaw: -0.495342768849508}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.046853268908582525
        size_b: 0.08477324446660614
        thickness: 0.014798688820470874
        pose: {x: -0.038284328635512205, y: 0.054799251353969736, yaw: 0.7603059215116534}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04790699389433638
        size_b: 0.04545736350206984
        thickness: 0.014525788302991595
        pose: {x: -0.08588010481537242, y: 0.021852264152933065, yaw: 1.6236381559522357}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05327730241989406
        size_b: 0.05395019340540113
        thickness: 0.014089237876341944
        pose: {x: -0.14699297452120366, y: -0.091558221068753, yaw: 1.5638694738329084}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06085271310274315
        size_b: 0.04459378147746078
        thickness: 0.017211815952374913
        pose: {x: 0.024318944743104476, y: 0.06563695254563492, yaw: -0.9376727662962754}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09491952134187191
        size_b: 0.06594950586995939
        thickness: 0.013010344819941268
        pose: {x: 0.1139768168158192, y: 0.0483815762791838, yaw: 1.955107349357192}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.042858193508010255
        size_b: 0.07684981175854241
        thickness: 0.015280479866899687
        pose: {x: -0.027149938087982328, y: -0.07661078095813709, yaw: -0.22095186102546593}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04741721868327178
        size_b: 0.07390526152522775
        thickness: 0.010376501771560118
        pose: {x: 0.0620263444981439, y: 0.0015597160542257793, yaw: 2.57399728178407}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06356802627277308
        size_b: 0.09996455118053343
        thickness: 0.01683277387850394
        pose: {x: -0.13856763406250144, y: 0.031064816737005146, yaw: 2.654674908557368}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04659814377480816
        size_b: 0.04981735828436916
        thickness: 0.011259029587568017
        pose: {x: -0.02056733973487765, y: 0.04038429713012184, yaw: 0.1651049707269956}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07241411268230485
        size_b: 0.07301148069696174
        thickness: 0.013914866701123723
        pose: {x: 0.010057774516618545, y: -0.009088681597171328, yaw: -0.46520988181730694}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09845760758544875
        size_b: 0.0974994551258796
        thickness: 0.01646330846176454
        pose: {x: 0.052334485124887586, y: 0.09433988524126743, yaw: 2.9133840217005798}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07528154654212513
        size_b: 0.08518897876147977
        thickness: 0.0111907631480914
        pose: {x: 0.08138770535188314, y: -0.06848019884163592, yaw: 2.4742606533441487}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09231250810971105
        size_b: 0.09406451072619486
        thickness: 0.01425344012677167
        pose: {x: -0.06736381966512704, y: -0.0659242637890788, yaw: 3.0909076882937274}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06477240389956432
        size_b: 0.06026493796696382
        thickness: 0.012604625541196426
        pose: {x: -0.13560178817299695, y: -0.07567947572975688, yaw: -1.521017277433377}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04818101562962655
        size_b: 0.05106115217341034
        thickness: 0.013071297209233949
        pose: {x: 0.11404361649377906, y: 0.061045533166281835, yaw: 1.414619258531677}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05196960901845182
        size_b: 0.059550642881946114
        thickness: 0.019936529219540228
        pose: {x: 0.14663930514677473, y: -0.09496136549666573, yaw: -0.32114856922804336}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.06491268911495746
        size_b: 0.05975333992639356
        thickness: 0.012923811471387046
        pose: {x: -0.0035109340189287686, y: -0.09125435309513408, yaw: -0.3979744717919509}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.0627678629183725
        size_b: 0.07061461800819663
        thickness: 0.014913357446956307
        pose: {x: -0.13670406510423275, y: 0.030079434910339847, yaw: -1.0263251984054267}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04622793590883703
        size_b: 0.07083813542360422
        thickness: 0.01979149611287103
        pose: {x: -0.05995976467564437, y: 0.022527162575956855, yaw: -1.1780303016510059}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05317662760490396
        size_b: 0.050982546628802
        thickness: 0.01124064896686664
        pose: {x: -0.03395644923574914, y: 0.0684988334582502, yaw: -2.870200315713449}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08705528815381311
        size_b: 0.05632410137763505
        thickness: 0.018249175399183457
        pose: {x: 0.13926822406504222, y: 0.039780669320212486, yaw: -2.656477715324974}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.046163388004106055
        size_b: 0.08234672304052199
        thickness: 0.01233249624994801
        pose: {x: 0.15892556296718582, y: -0.0930441593151479, yaw: 0.5659852833917762}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048481527748518126
        size_b: 0.052161301941611574
        thickness: 0.010125694753491342
        pose: {x: 0.04985325858983622, y: 0.0663918677635435, yaw: 1.8444100680605864}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05755707103490858
        size_b: 0.06184131081970949
        thickness: 0.012346853491289686
        pose: {x: 0.13086252604884754, y: -0.032915098831622996, yaw: -1.8932602491291273}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09976916722073997
        size_b: 0.04751006310041472
        thickness: 0.017000142151273753
        pose: {x: -0.0833388623962264, y: -0.056770988387574634, yaw: -0.5164886505646176}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04696062304396166
        size_b: 0.08432281433619947
        thickness: 0.014987459259075582
        pose: {x: -0.11086098361306326, y: 0.02315625268300059, yaw: -2.9562077561991407}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08161296540069837
        size_b: 0.06256142025786271
        thickness: 0.011504875008868131
        pose: {x: -0.07579020404089215, y: -0.08356724482831612, yaw: 0.8819097832279557}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.084382271510034
        size_b: 0.09255648839820034
        thickness: 0.013812275560701392
        pose: {x: 0.02734172875847124, y: -0.10244928452977804, yaw: 0.00655042627414959}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06196194636931315
        size_b: 0.07454707916502162
        thickness: 0.011080447571408962
        pose: {x: -0.04003093490089879, y: 0.013071128176750019, yaw: -0.31262412009156826}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06121448604459654
        size_b: 0.07866936481307346
        thickness: 0.012420000963878372
        pose: {x: 0.10246717869316138, y: -0.06213856746199928, yaw: 2.962726059087351}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07094036937219052
        size_b: 0.07602710788229543
        thickness: 0.017568451250681617
        pose: {x: 0.11615173603684811, y: 0.08656984545568941, yaw: 2.1334718499282106}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06649192440665397
        size_b: 0.05498251521002025
        thickness: 0.018395416676439104
        pose: {x: 0.015545429929055637, y: 0.09685805274615317, yaw: -0.966353307173557}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06407574087013158
        size_b: 0.09186430697769452
        thickness: 0.010598730816471485
        pose: {x: 0.0605566685354689, y: 0.04262630690082858, yaw: -2.6436469668217706}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.0441359378282921
        size_b: 0.09300143125272806
        thickness: 0.011379092832824855
        pose: {x: -0.11926088160370298, y: 0.08057290722922644, yaw: 1.9322500214405034}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0934152372632085
        size_b: 0.08585793349371398
        thickness: 0.013174789529495672
        pose: {x: 0.12874713801603624, y: 0.0026303456091757438, yaw: -2.689058459895305}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06035631857855064
        size_b: 0.09110805155591678
        thickness: 0.010289730022579314
        pose: {x: -0.1160458594062788, y: 0.03385165722293054, yaw: -0.046241393916466755}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0474730445303002
        size_b: 0.056892049261266495
        thickness: 0.01837228247931954
        pose: {x: -0.15520139153548682, y: -0.09053545375507085, yaw: -1.9805865108826801}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04060991956953187
        size_b: 0.0968491831183251
        thickness: 0.016475875938824575
        pose: {x: -0.014108416618890979, y: -0.07920626845699374, yaw: 2.832491941624557}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04276514937915668
        size_b: 0.09306012794944213
        thickness: 0.01439814970531637
        pose: {x: 0.12666441483829285, y: 0.08655061759027027, yaw: 2.5140892831158004}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.060798217218234474
        size_b: 0.08953609845696037
        thickness: 0.017078034661762585
        pose: {x: -0.056906010612055066, y: -0.029781408865236628, yaw: -0.6292142791883024}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.052670789181064305
        size_b: 0.04233292730167703
        thickness: 0.010918015506418289
        pose: {x: -0.02506498328380352, y: 0.08198186050661324, yaw: -2.5937744722354865}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06739348420937735
        size_b: 0.061894863247961236
        thickness: 0.010127797778146663
        pose: {x: 0.008084269391003707, y: -0.014385400831311679, yaw: 2.4072727437148718}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09511398141880817
        size_b: 0.046285596540314715
        thickness: 0.018318496703354444
        pose: {x: 0.08955386471091406, y: -0.0878146213430282, yaw: 1.7370820884299656}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.04995862693816347
        size_b: 0.07060868362484904
        thickness: 0.01988146893966507
        pose: {x: 0.10811404095590768, y: -0.07939147092995644, yaw: 2.5419778484614515}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04541640166428504
        size_b: 0.04146844783598657
        thickness: 0.01285239079470927
        pose: {x: 0.024246266715562764, y: -0.08853573976898671, yaw: -1.6062788702249227}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0459159831467584
        size_b: 0.056101924520413606
        thickness: 0.014435893155850876
        pose: {x: 0.012175076417968306, y: -0.02486403530140284, yaw: 1.5019676550035745}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.047286167272152645
        size_b: 0.08043196835887301
        thickness: 0.01539248437670172
        pose: {x: -0.00034745575650724225, y: 0.05047085563371573, yaw: -0.4728204074158038}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04243884394164696
        size_b: 0.060332694224797825
        thickness: 0.010258381213991061
        pose: {x: -0.1360399058984531, y: 0.0022157629083626174, yaw: 1.2190203537918967}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04197036556208407
        size_b: 0.059717423863645244
        thickness: 0.0134789057172064
        pose: {x: 0.12198052215447794, y: 0.00044183456679389166, yaw: 2.1511029171239198}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07009193483946752
        size_b: 0.04464133022618131
        thickness: 0.01564699628742253
        pose: {x: 0.07023536780166076, y: 0.07557125009446652, yaw: 0.8298631705468136}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09855551793402154
        size_b: 0.05594644824965371
        thickness: 0.017554297666464852
        pose: {x: -0.08319296146013064, y: -0.029055691078663765, yaw: -1.8816458495821784}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04840210519768247
        size_b: 0.04152103343784572
        thickness: 0.015844758973386296
        pose: {x: -0.08791686861919028, y: 0.12022870638713601, yaw: 0.9614536954253703}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.041362811642190744
        size_b: 0.0448855199462219
        thickness: 0.015297481272381952
        pose: {x: -0.12335070221652676, y: -0.031063788289257488, yaw: -1.026310690935817}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04799880748897651
        size_b: 0.07379042888609856
        thickness: 0.019742205418383008
        pose: {x: -0.00029998811994411123, y: -0.01861811210245712, yaw: -0.18532140870587233}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05381651174168308
        size_b: 0.06303041755800297
        thickness: 0.01868903469656287
        pose: {x: -0.05425620637148956, y: 0.016439613244406542, yaw: -2.4078468062641933}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06784553811898766
        size_b: 0.0728341440553732
        thickness: 0.012216850418800912
        pose: {x: -0.1045186332496161, y: 0.08871054779671972, yaw: 1.968231376110297}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05050054179137825
        size_b: 0.06603406878713669
        thickness: 0.014156637557761021
        pose: {x: 0.09546889679872536, y: -0.09281890977395023, yaw: 2.7993548547391978}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041317401226749845
        size_b: 0.08532141105671062
        thickness: 0.011251437626850349
        pose: {x: 0.052509618005488895, y: 0.018377734470209017, yaw: -2.3978787871320186}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08296941533362698
        size_b: 0.09402861992410172
        thickness: 0.013706816672569306
        pose: {x: 0.06505806145113563, y: 0.09646384531972169, yaw: -0.9558462446493219}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07076048863619931
        size_b: 0.04338810613601156
        thickness: 0.01187923363101848
        pose: {x: 0.11428504582018603, y: 0.03134885279310684, yaw: 2.2427023371210844}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05784715105870207
        size_b: 0.0426200493482667
        thickness: 0.012670751281665239
        pose: {x: 0.02535863187046225, y: -0.10432014420027493, yaw: -1.0298741982236495}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.05250083844839937
        size_b: 0.049392995253977764
        thickness: 0.014938804837304948
        pose: {x: -0.04193187712005372, y: -0.09771528195568384, yaw: -0.48294995980070343}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.053544637807940276
        size_b: 0.07545365919328426
        thickness: 0.016139796431684908
        pose: {x: -0.00897180450773824, y: 0.08346308891750945, yaw: -0.6190455241210917}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07298436632145192
        size_b: 0.04909471669489883
        thickness: 0.011930092471352972
        pose: {x: 0.07207132149219495, y: 0.046992493998622986, yaw: 0.3728725514499085}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04778557700749003
        size_b: 0.09336346096806167
        thickness: 0.017754321810953978
        pose: {x: -0.06966080322028409, y: 0.021083034220563568, yaw: 2.8042833420703195}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.08153971068341419
        size_b: 0.058410047855583125
        thickness: 0.015065448032423512
        pose: {x: 0.08405326296986329, y: -0.03502889401816525, yaw: 1.8199761567645147}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04745620721795345
        size_b: 0.07266346164043158
        thickness: 0.010807210674124997
        pose: {x: -0.12753430541319907, y: -0.08014433477408658, yaw: -0.1258241481103357}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05052602943523254
        size_b: 0.052831339086621625
        thickness: 0.014080033531004833
        pose: {x: 0.05067818747869643, y: -0.10434491365714704, yaw: -0.03353200414946089}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0750658798674467
        size_b: 0.07130551622412351
        thickness: 0.014688140201087146
        pose: {x: 0.01215261434905543, y: 0.0009912654543240418, yaw: 1.3630412452596978}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04872262424463883
        size_b: 0.07338317313634643
        thickness: 0.014023062530822722
        pose: {x: -0.08461495524538361, y: 0.10265607988178008, yaw: 0.710509404457623}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.0722230521284927
        size_b: 0.05882844399245131
        thickness: 0.01213612214311683
        pose: {x: 0.005893868368063687, y: 0.07689270271879081, yaw: 1.6876533934643474}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.050910535479264704
        size_b: 0.06368428297933096
        thickness: 0.013996592885195176
        pose: {x: -0.061198844933077756, y: 0.09757398289551669, yaw: -3.072902060929793}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.054936287162439555
        size_b: 0.046677593246269196
        thickness: 0.015958791918738155
        pose: {x: 0.030346590561754816, y: -0.03207466116852163, yaw: -2.555813867576796}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08081911786814235
        size_b: 0.07651700874660589
        thickness: 0.019841870634975212
        pose: {x: 0.11052419164532049, y: 0.016573882290693454, yaw: 1.150441169899917}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09679755437136045
        size_b: 0.06866852117184172
        thickness: 0.011380982825526015
        pose: {x: -0.12087619413604817, y: 0.032141860881224726, yaw: 0.19732974772836132}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04672870537600228
        size_b: 0.0876169180270987
        thickness: 0.01817705899127038
        pose: {x: 0.09269031854453438, y: -0.09645393669625069, yaw: 2.4533702255503336}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.052056738995367065
        size_b: 0.07160004872813516
        thickness: 0.017989864627747473
        pose: {x: -0.10351688994839608, y: -0.07426246028663755, yaw: -2.2879154877116665}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04906456292390147
        size_b: 0.061669833544132135
        thickness: 0.011133542718808115
        pose: {x: -0.012852307369657062, y: -0.10841955890320892, yaw: 1.412700953862414}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04314275531855456
        size_b: 0.05637689889151605
        thickness: 0.0127615961062263
        pose: {x: -0.057491306818851465, y: -0.054015369798675036, yaw: 1.5211042057179487}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: trapezoid
        size_a: 0.05427677324757219
        size_b: 0.08209527764935842
        thickness: 0.012382583004804552
        pose: {x: 0.06138842155109875, y: 0.00974801353443916, yaw: 0.843315876839823}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06448990355382332
        size_b: 0.04427333314812279
        thickness: 0.01642819524089748
        pose: {x: -0.13901855064282934, y: 0.010555810623975925, yaw: 2.4575947951374353}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06210877195826267
        size_b: 0.08751194669095128
        thickness: 0.015728861903506128
        pose: {x: -0.10936100764548444, y: 0.052662554827272556, yaw: 2.990399252698598}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.061028026210981315
        size_b: 0.08525189559323755
        thickness: 0.015129932263466487
        pose: {x: 0.03669457408946672, y: 0.1077958381970742, yaw: 0.9850870484797545}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06411349690358158
        size_b: 0.04482380520211238
        thickness: 0.012854650656863647
        pose: {x: -0.04600535729741134, y: -0.09460304227438104, yaw: 2.13054305516897}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09157415277705355
        size_b: 0.08855919231886528
        thickness: 0.014530159319674716
        pose: {x: -0.0568788710697857, y: -0.02044222846981164, yaw: -1.3785528766767572}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0849509529542235
        size_b: 0.06790870579115124
        thickness: 0.014014809599828957
        pose: {x: 0.0716551753939623, y: -0.08127714526665691, yaw: -2.2244636162927676}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.052029044023265886
        size_b: 0.09649975119374149
        thickness: 0.015459460237363509
        pose: {x: -0.13557425907837364, y: -0.08420579405034095, yaw: 2.884189870044067}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.05125080279936489
        size_b: 0.06924174864549859
        thickness: 0.01408145531813225
        pose: {x: 0.13272080441047132, y: -0.03562746973026419, yaw: -2.7767495954726904}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07257861907125886
        size_b: 0.07880677246187734
        thickness: 0.014929452314432271
        pose: {x: -0.01937431648830748, y: -0.09983410888597326, yaw: -0.21932473678519449}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08537974125980193
        size_b: 0.041598126091110646
        thickness: 0.01737644230386544
        pose: {x: 0.1411046791769451, y: 0.08466546204466577, yaw: 1.0985011735450128}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05577067124789154
        size_b: 0.08820265996288454
        thickness: 0.018558129171565414
        pose: {x: 0.01724730228766977, y: 0.05928880006487841, yaw: 1.4785513888378032}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06560523265308524
        size_b: 0.04933553308059655
        thickness: 0.011234692225826381
        pose: {x: -0.09754619935409456, y: 0.05301981451538243, yaw: -1.2883790505007897}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04889200650439718
        size_b: 0.06322629048545368
        thickness: 0.016990404278474418
        pose: {x: 0.09689958042324917, y: 0.026816482542825065, yaw: -1.9983891526630237}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04896812814160669
        size_b: 0.09289336957429137
        thickness: 0.01804476468790303
        pose: {x: -0.11573505467206502, y: -0.0975654869139253, yaw: -1.729082327442449}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.09799754818319154
        size_b: 0.06405356167149069
        thickness: 0.01961756598348703
        pose: {x: 0.07799675527953429, y: -0.05313580120774511, yaw: 0.9423358030599571}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09254951298397905
        size_b: 0.09723552283785039
        thickness: 0.019279920372791068
        pose: {x: -0.031080692358085887, y: -0.017518090056999377, yaw: 2.703113496196697}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04531399616958069
        size_b: 0.05233628851082284
        thickness: 0.01634040204503178
        pose: {x: 0.09272305716460036, y: 0.10672293569425575, yaw: -2.701098345603234}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0420333809241547
        size_b: 0.040214816799662316
        thickness: 0.019403990843893142
        pose: {x: 0.08713808444325408, y: 0.009527728790340806, yaw: 0.5040753215296698}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.044777767128197886
        size_b: 0.0967659490872578
        thickness: 0.014448363011512734
        pose: {x: -0.10064361903177359, y: -0.08874587529792735, yaw: 0.548841419513237}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09714013496876255
        size_b: 0.05934890374170872
        thickness: 0.0181669123730044
        pose: {x: 0.09017033511862924, y: -0.06404848817478197, yaw: -0.8318228099497862}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.052385617747890086
        size_b: 0.0441056246360212
        thickness: 0.012447400079178092
        pose: {x: -0.014517917255389617, y: -0.047711011810588, yaw: -2.887943453171175}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04074004549268137
        size_b: 0.08587761715389913
        thickness: 0.014150103251879521
        pose: {x: -0.10290037918226726, y: 0.07647503024729552, yaw: -2.5385755009835336}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.040357380120949575
        size_b: 0.04022658253826102
        thickness: 0.012316758668112465
        pose: {x: 0.023689461791972594, y: -0.09334985841712279, yaw: -2.621648054134032}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08373836890472251
        size_b: 0.06171364703402542
        thickness: 0.017089936961395463
        pose: {x: -0.007626415517911406, y: 0.09990937794180924, yaw: -1.6991913522983422}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05470070377345695
        size_b: 0.09189307509156708
        thickness: 0.014761032807049358
        pose: {x: 0.11768893303258834, y: 0.047200628393779254, yaw: 2.1894122214773084}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0534643498000743
        size_b: 0.09823307412431145
        thickness: 0.015086883873044602
        pose: {x: -0.0290397200475922, y: 0.009908555803323699, yaw: 1.891005112077294}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06920284799833223
        size_b: 0.09515046503583645
        thickness: 0.012444205665739604
        pose: {x: 0.022440482301075315, y: -0.012259455658404694, yaw: 3.099115289760843}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.04142695411117335
        size_b: 0.09354778283887774
        thickness: 0.016223559563147957
        pose: {x: 0.10079574220933382, y: -0.09521803115363095, yaw: 2.1078919658496993}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.055472461659954134
        size_b: 0.06942311693714934
        thickness: 0.015079940807411223
        pose: {x: -0.03454980604262889, y: -0.11035316519942426, yaw: 2.0916181127204547}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046607351555427994
        size_b: 0.045187158801221435
        thickness: 0.011210646611074633
        pose: {x: -0.15508585881843587, y: -0.06524744108183075, yaw: 3.1239325037641548}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0739853674781292
        size_b: 0.05390179950188912
        thickness: 0.01274603571499649
        pose: {x: -0.10095819214184114, y: -0.010867572371239614, yaw: -2.5065181018057348}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.06862359775290049
        size_b: 0.09370051181590983
        thickness: 0.012878990255529287
        pose: {x: -0.046603674738732837, y: 0.067630388077698, yaw: -2.8371503914788376}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060772153740491774
        size_b: 0.04329962898040707
        thickness: 0.012195517008931428
        pose: {x: -0.09179172220495783, y: -0.08567277628342278, yaw: -0.6493073423798301}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04786070859076331
        size_b: 0.08298178219925281
        thickness: 0.013958616302193784
        pose: {x: 0.12735965138432562, y: 0.04413963411695129, yaw: -0.11763276668907219}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05170192201986964
        size_b: 0.06025758783060483
        thickness: 0.010664316472708745
        pose: {x: 0.05657746425402685, y: 0.0742697520898021, yaw: 1.5141881451217918}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.08456854665529784
        size_b: 0.060684341174851227
        thickness: 0.019375074543654454
        pose: {x: 0.0017469621164287463, y: -0.08239894040490822, yaw: -1.9393182045537367}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.07177782126754523
        size_b: 0.06603166791287304
        thickness: 0.013431905806283994
        pose: {x: 0.1313427649069934, y: -0.10044665679417242, yaw: 1.9347443746832784}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04675506919968491
        size_b: 0.042607482105860704
        thickness: 0.010703359287828127
        pose: {x: -0.15870211966028838, y: -0.09286079761715627, yaw: -1.8556888155471527}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.055935434592997976
        size_b: 0.0629468663425986
        thickness: 0.01172432259788401
        pose: {x: 0.07291375342025772, y: 0.07083441738674465, yaw: 2.9961702297840116}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.06689647469239902
        size_b: 0.04313550979441714
        thickness: 0.014281133421994472
        pose: {x: -0.01292604905000852, y: -0.00798535860968938, yaw: -2.314623373658021}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04298318771856133
        size_b: 0.08928215032435055
        thickness: 0.018301670126462014
        pose: {x: -0.0663773439183166, y: 0.12164817559371466, yaw: -0.8026516421220213}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.043810273979692116
        size_b: 0.05103250808626451
        thickness: 0.014237296755762071
        pose: {x: 0.13970681692344802, y: -0.01065580199301161, yaw: -2.027402593799071}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.042853543626801924
        size_b: 0.07680052893829037
        thickness: 0.016691488719025992
        pose: {x: -0.07311543053344531, y: 0.07767542825090046, yaw: -2.2402469600760098}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04538436665615557
        size_b: 0.08746768028625873
        thickness: 0.015601922693521146
        pose: {x: -0.14636619247589933, y: 0.10468808931552848, yaw: -1.345251782795075}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06343960472507457
        size_b: 0.07081740016547516
        thickness: 0.010043921129347471
        pose: {x: 0.07475019974708688, y: -0.08756122640220909, yaw: -1.973944372371642}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05127310046995489
        size_b: 0.08675990910602788
        thickness: 0.013010743671416436
        pose: {x: 0.017872635760769334, y: 0.08000389089819498, yaw: 1.249369837769228}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.0466227911394193
        size_b: 0.06716947676929783
        thickness: 0.015308117541299541
        pose: {x: 0.1240752733131271, y: -0.03017080008336752, yaw: -2.0049403831123773}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.041235736687651396
        size_b: 0.08739999879537946
        thickness: 0.014299408130168396
        pose: {x: -0.003729275069855348, y: -0.025370665483230304, yaw: -1.3742954714739957}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051517390194822266
        size_b: 0.051236339634118694
        thickness: 0.017436653162068112
        pose: {x: -0.09498349567087362, y: 0.053761117278995685, yaw: -2.534612116261161}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04133244095553151
        size_b: 0.046368220824979677
        thickness: 0.013214943260485138
        pose: {x: -0.031116465536384086, y: 0.060336945513883744, yaw: -2.095876402204858}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.048157445698307724
        size_b: 0.07204501579584022
        thickness: 0.014567828291499801
        pose: {x: 0.07234327729536258, y: 0.10507752487318006, yaw: -1.7180758480131046}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04453617424276637
        size_b: 0.09831432669393135
        thickness: 0.01948612876631082
        pose: {x: -0.10039334051068484, y: -0.03578670152379103, yaw: 0.5870115189097285}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.053519899534430676
        size_b: 0.046331428630822416
        thickness: 0.014961223569395367
        pose: {x: 0.12211153751648354, y: 0.031943324255379296, yaw: 2.9982963648526617}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06609083754818286
        size_b: 0.08701214191234825
        thickness: 0.017431489092973342
        pose: {x: 0.14475927581600942, y: 0.09878243581301172, yaw: 1.3743412957640544}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.051035991153995985
        size_b: 0.04303934510505821
        thickness: 0.017767696842351653
        pose: {x: 0.10091881717494341, y: -0.016316074211777803, yaw: 2.161388825756645}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.0930172787638322
        size_b: 0.08408493922134261
        thickness: 0.011181418562297173
        pose: {x: 0.014623412136953451, y: 0.0590030447218097, yaw: -2.4114429573634872}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05117433862728801
        size_b: 0.05523782506393454
        thickness: 0.012899030423384267
        pose: {x: -0.09099476858295892, y: -0.07658263887941326, yaw: 0.40445822154105615}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09199329497371805
        size_b: 0.05891691947494372
        thickness: 0.012565152308767587
        pose: {x: -0.02870862796336346, y: -0.027660382623862223, yaw: 2.431728247520901}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04754193037277698
        size_b: 0.0819641392274948
        thickness: 0.013955829155534083
        pose: {x: -0.11547106764884386, y: -0.027646873555722526, yaw: 1.800604249856316}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.046711187445977034
        size_b: 0.04033787130716088
        thickness: 0.01189672539994232
        pose: {x: -0.08191253405524337, y: 0.07546472153165629, yaw: -2.637938556406461}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.08012892777803018
        size_b: 0.08073888589147889
        thickness: 0.013411849059851547
        pose: {x: 0.13402441840804927, y: -0.08665075896106955, yaw: 0.2322553396461422}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06840113532652184
        size_b: 0.049755546484812424
        thickness: 0.015337074957562022
        pose: {x: 0.053609486226443154, y: -0.07271783291065126, yaw: 3.1191835339831986}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04280096260757057
        size_b: 0.05158348951747698
        thickness: 0.01752823707416138
        pose: {x: -0.04872046874636568, y: -0.09356231366535521, yaw: 1.3410994752656569}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0740928141350706
        size_b: 0.050683611452357065
        thickness: 0.014264605553014283
        pose: {x: 0.034814706714533794, y: 0.07013875072735332, yaw: 0.3516298713716921}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06244554468535622
        size_b: 0.07045465969303949
        thickness: 0.01620401695401081
        pose: {x: 0.1540018449809761, y: -0.04692173492298525, yaw: -2.966787358449623}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0630320816065906
        size_b: 0.06711655731863125
        thickness: 0.018355700138430096
        pose: {x: 0.018913879271531514, y: -0.046179495534522774, yaw: -0.3890318101840715}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04080241019314837
        size_b: 0.09980531509066037
        thickness: 0.013301057007815953
        pose: {x: -0.08005674448286261, y: -0.03496169028675965, yaw: -0.8815577374603683}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06335562988935006
        size_b: 0.09554707432176605
        thickness: 0.010789737272041305
        pose: {x: -0.07828291683516538, y: 0.06343658721143672, yaw: 1.060741750074782}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05397578209248898
        size_b: 0.06511829209870415
        thickness: 0.018655199208859222
        pose: {x: -0.15292917333541042, y: 0.009272594178980909, yaw: 0.6034736052396452}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06897941066646526
        size_b: 0.060591097020143446
        thickness: 0.01692588471283707
        pose: {x: 0.08525998903352958, y: -0.0701191122945395, yaw: -0.20140758970532158}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.046325947819524906
        size_b: 0.08106179173539363
        thickness: 0.017266796915760583
        pose: {x: 0.12861434576374028, y: 0.062402630357279804, yaw: -2.638703387927178}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06163921505710948
        size_b: 0.08271987746510276
        thickness: 0.012653880459621918
        pose: {x: 0.14202215853097708, y: 0.024932692712515636, yaw: -2.825020343142685}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09743626484468551
        size_b: 0.07200757626757884
        thickness: 0.014910572278751064
        pose: {x: 0.04303396266843215, y: -0.00043499565689553155, yaw: 2.7502463398209196}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.08368293963866064
        size_b: 0.08690716726624659
        thickness: 0.015320397120149088
        pose: {x: 0.11883493202639314, y: -0.09833872711477504, yaw: 0.677941449735143}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05030901192592406
        size_b: 0.06369658772001693
        thickness: 0.012318370978642858
        pose: {x: -0.13052579592730063, y: -0.005013608047426399, yaw: 1.8376304825317549}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057589181097570746
        size_b: 0.05678221884396791
        thickness: 0.017181330350327505
        pose: {x: -0.0797352033959304, y: -0.05201801822474744, yaw: -1.146366334298992}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.0446446150363982
        size_b: 0.0966615051952854
        thickness: 0.011879938312779476
        pose: {x: 0.037140076517167636, y: 0.1001200407435634, yaw: -0.57743666898494}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06946576539649463
        size_b: 0.040953556027722514
        thickness: 0.013563848005709398
        pose: {x: -0.02651173100722734, y: 0.09095122134177383, yaw: 3.093137999341873}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09444428244542527
        size_b: 0.05443540515846519
        thickness: 0.01792335158085595
        pose: {x: -0.12865642584911988, y: 0.08660002636824804, yaw: 1.0703329479542711}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07709924559593251
        size_b: 0.09017372748913835
        thickness: 0.018382679256042988
        pose: {x: 0.036011498354453025, y: -0.0860559098200764, yaw: 2.9156722672437345}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06662487218483404
        size_b: 0.054984417467698166
        thickness: 0.012852797333720953
        pose: {x: -0.07720687704175179, y: 0.10053732691365064, yaw: 0.8778362934892314}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08764905348657777
        size_b: 0.09667304482376363
        thickness: 0.017639249529094146
        pose: {x: 0.13114638670617182, y: -0.026723486880230657, yaw: 1.0425327055659146}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.046664417395473654
        size_b: 0.056014458330831546
        thickness: 0.016941797407474667
        pose: {x: -0.15494852469732223, y: 0.07675000196015602, yaw: 1.1505516127966153}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08322391404546123
        size_b: 0.05509245580723693
        thickness: 0.011191982510805328
        pose: {x: -0.06555892456738689, y: 0.022252668990054375, yaw: 1.5410370104328983}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.09919253779547188
        size_b: 0.05091586328636388
        thickness: 0.011794959388391072
        pose: {x: 0.08449472169026359, y: 0.056975952312325995, yaw: 0.23687524809962168}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04946964304452308
        size_b: 0.07436582131665001
        thickness: 0.01633319336247739
        pose: {x: -0.12259804612365932, y: -0.0023915835492535342, yaw: 2.8123624584649622}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06140033264464668
        size_b: 0.09732141113955567
        thickness: 0.018185426194737897
        pose: {x: 0.002002040081812928, y: 0.09015612465236167, yaw: -0.9803153518969814}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.05034792652599153
        size_b: 0.047159071393486296
        thickness: 0.013125911028006679
        pose: {x: -0.15081549894753682, y: -0.05913322736731262, yaw: 0.6165212617119984}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09679482563252206
        size_b: 0.06241394510608128
        thickness: 0.012974831761403781
        pose: {x: -0.04032401836725011, y: -0.07943586876560213, yaw: 0.7300017099352805}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08066090777891838
        size_b: 0.0734289134472364
        thickness: 0.014571315379355906
        pose: {x: -0.11851694264710944, y: -0.06218544609347518, yaw: -0.24995519000476563}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05372932128260697
        size_b: 0.042508140664617985
        thickness: 0.015830907441239835
        pose: {x: -0.1250525565847399, y: 0.03500721080707028, yaw: -0.8881505997341876}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08330223791148325
        size_b: 0.054013418980728596
        thickness: 0.016357682828031017
        pose: {x: 0.015818930206091597, y: 0.03549431495847041, yaw: 2.2788129318886066}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046518598314021525
        size_b: 0.05427439166036433
        thickness: 0.012117392532324777
        pose: {x: 0.03437439586884372, y: 0.11517542052147861, yaw: -0.8788784979548168}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.058481161564493525
        size_b: 0.06440680820436358
        thickness: 0.01097204176366686
        pose: {x: 0.036023114256270944, y: -0.0741177183044183, yaw: 1.3179706774151798}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.042598301671788054
        size_b: 0.06017904340618625
        thickness: 0.019577541257696625
        pose: {x: 0.1474758133721489, y: 0.023077548201209885, yaw: -0.3800953100859945}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08525162706418486
        size_b: 0.052221132490134575
        thickness: 0.016434882363168854
        pose: {x: -0.044495127277126345, y: 0.08957930951402332, yaw: 1.0718791959372913}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07712979034853157
        size_b: 0.04892543685352459
        thickness: 0.0168948108162405
        pose: {x: -0.055620865493252986, y: -0.01137382214900537, yaw: 3.101680980709669}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05440736166600661
        size_b: 0.052647723598734625
        thickness: 0.011495178417196413
        pose: {x: 0.0803292803294968, y: 0.09764602425241609, yaw: -1.7800357026752587}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08760000381034538
        size_b: 0.0663599459230618
        thickness: 0.01658056664719788
        pose: {x: 0.00782021319556317, y: -0.08210648482141134, yaw: 1.048541727747864}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09147403832834125
        size_b: 0.05690530108993659
        thickness: 0.015175345305770312
        pose: {x: 0.04863800940923452, y: 0.10198194368370975, yaw: -0.8793696329185807}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.09697623224175012
        size_b: 0.05013281457765886
        thickness: 0.013129614643446606
        pose: {x: 0.0017220869954775175, y: 0.01513321481730534, yaw: -1.326899656130967}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.06374111095234546
        size_b: 0.07462696948328698
        thickness: 0.010329496633610163
        pose: {x: -0.04140162798009389, y: 0.09749071147583735, yaw: 0.9857715514197567}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07053872157051219
        size_b: 0.0911679253511544
        thickness: 0.011190574413408262
        pose: {x: 0.12471292708585183, y: 0.07863961990660676, yaw: 1.5199388947988517}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09546576987019695
        size_b: 0.07775613353327973
        thickness: 0.015094958999340257
        pose: {x: -0.1219074109439691, y: 0.06630178556152805, yaw: 2.1351257667910204}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041778758197111965
        size_b: 0.044177164271347595
        thickness: 0.01455210942314426
        pose: {x: -0.05882944747892603, y: -0.12089695560779928, yaw: -0.23538626508170912}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08442855377628278
        size_b: 0.07186290164357054
        thickness: 0.017599353487925413
        pose: {x: -0.0999632596145029, y: -0.06919573529258513, yaw: -1.7915754926740746}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08640619189505919
        size_b: 0.0939932981570601
        thickness: 0.011588827468233058
        pose: {x: 0.10500766440528095, y: -0.017694180816753405, yaw: 1.204935679806466}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07909706719348517
        size_b: 0.06260386771075943
        thickness: 0.01968078598378555
        pose: {x: -0.027881936405989516, y: 0.006653396537490142, yaw: -0.7489744019375584}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04742844588695033
        size_b: 0.0428885724283537
        thickness: 0.017424801735001234
        pose: {x: -0.03913026651771126, y: 0.09060767792465366, yaw: -0.30061441757033913}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06600503666565738
        size_b: 0.05079873591923914
        thickness: 0.011634477881255241
        pose: {x: 0.02002621002501337, y: 0.08573467226088563, yaw: -2.414877592992083}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08176346838820073
        size_b: 0.04183450217239551
        thickness: 0.010753420894730815
        pose: {x: 0.10207596403679639, y: 0.08042994579915347, yaw: 0.11111844704479523}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05818651381165857
        size_b: 0.05958107625298635
        thickness: 0.012728562271843687
        pose: {x: 0.11309626662278052, y: -0.008068400311858959, yaw: -1.1508918553910725}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.051447902673246206
        size_b: 0.06497340015828228
        thickness: 0.016312204328481288
        pose: {x: -0.009638792175507421, y: -0.09448981501365841, yaw: 2.733902205961738}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.0674811794404104
        size_b: 0.08678599575535206
        thickness: 0.014834845118632044
        pose: {x: -0.12365667635215505, y: 0.011134295071702216, yaw: -2.462310318549173}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04634232742119261
        size_b: 0.07515479093837288
        thickness: 0.016573389771861718
        pose: {x: -0.11003813448547575, y: 0.10777019066684912, yaw: 1.8347677459693168}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09076735476275447
        size_b: 0.08647837884525708
        thickness: 0.014978987150379684
        pose: {x: 0.09351708664350614, y: -0.07321001568042264, yaw: -0.07564034013874288}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.042347592860789963
        size_b: 0.09478768439681973
        thickness: 0.01797287652897693
        pose: {x: 0.15631335427222706, y: 0.06768737779328826, yaw: 2.003618179921461}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.048157451173971404
        size_b: 0.05287924669118799
        thickness: 0.010699045876080048
        pose: {x: 0.10540611012425313, y: -0.10362839371127008, yaw: 2.437737205956803}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.06564365511478826
        size_b: 0.08599497798634194
        thickness: 0.01839122362737465
        pose: {x: 0.09318714336204728, y: 0.10409260862477807, yaw: -1.3295657181425777}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08035313383941725
        size_b: 0.09758560466404595
        thickness: 0.017868119047264087
        pose: {x: 0.0021384711360678266, y: 0.020923854822039484, yaw: -2.9301915405261076}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.08366258733586011
        size_b: 0.0869222238821889
        thickness: 0.014879258784279703
        pose: {x: -0.04524668926960537, y: -0.02747106641217642, yaw: 2.894973421946088}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08138017391558419
        size_b: 0.057975720140023404
        thickness: 0.012831968537810521
        pose: {x: 0.13734464547240968, y: 0.0038231404795544266, yaw: -0.33886914149220404}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0896548485311533
        size_b: 0.055477642025481506
        thickness: 0.015659032735605073
        pose: {x: 0.07808259380394242, y: 0.02656014164718487, yaw: -1.8226437822581596}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.061173776630530044
        size_b: 0.05723407958278892
        thickness: 0.016079417414010255
        pose: {x: -0.0691416898352116, y: 0.08376507795606308, yaw: 0.02066700907330521}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0723450848053333
        size_b: 0.05416848278637662
        thickness: 0.013351637707157272
        pose: {x: -0.1368735188230619, y: 0.014159045061589742, yaw: 2.2073723218995482}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.051631307023265
        size_b: 0.06336494411310921
        thickness: 0.012781204071784926
        pose: {x: -0.014001319640742721, y: 0.023688492383826115, yaw: -2.0400874692740807}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04226782220222612
        size_b: 0.08811207449286554
        thickness: 0.013568485924205006
        pose: {x: -0.001294440566195737, y: 0.09078157661998862, yaw: 1.9355122745648874}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05975409081550585
        size_b: 0.06642884098134297
        thickness: 0.018319041202150242
        pose: {x: -0.08009104020845788, y: 0.05323542205511839, yaw: -2.2517405785976323}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08847136349295742
        size_b: 0.08128094444074677
        thickness: 0.010254431236179985
        pose: {x: -0.0931062362881732, y: -0.02070325587575625, yaw: 2.6115608148770892}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.095839005364688
        size_b: 0.07800781001093623
        thickness: 0.018632848370830325
        pose: {x: -0.0068122714768670545, y: -0.08477758268831559, yaw: -0.22254353282732842}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04325129934674235
        size_b: 0.059461917790794724
        thickness: 0.014781671269055434
        pose: {x: -0.1482128678757105, y: 0.07647722829673509, yaw: 0.5597887850037315}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08832393768165166
        size_b: 0.0928344162982207
        thickness: 0.019035435771031388
        pose: {x: 0.11395941324649203, y: -0.0640640527223218, yaw: -2.6745980091032897}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.052505539576775985
        size_b: 0.056913282220480504
        thickness: 0.015969328878748926
        pose: {x: 0.04152131211300844, y: -0.01458843420514283, yaw: 2.1020337874898107}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.05781513618375791
        size_b: 0.05392386936922207
        thickness: 0.013566305821708815
        pose: {x: 0.07082527518537932, y: 0.05158929541896978, yaw: -1.805516686142271}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04890282335445174
        size_b: 0.08253712942788041
        thickness: 0.015579271599293362
        pose: {x: -0.12784848049931866, y: 0.019762054854060268, yaw: 1.1855806626012004}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05401005358262745
        size_b: 0.05422958201932042
        thickness: 0.011543346653365087
        pose: {x: -0.10214928107350087, y: -0.10048429172548934, yaw: 2.013376573147389}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07127492772020023
        size_b: 0.04598082420508306
        thickness: 0.012301305872773179
        pose: {x: -0.02582982532238909, y: 0.007622939547701019, yaw: -3.1380620356573456}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042387987423405694
        size_b: 0.06846413557271883
        thickness: 0.010116887506085118
        pose: {x: -0.15156424299244634, y: -0.06577487086621613, yaw: -1.8139233402084778}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09277382754406968
        size_b: 0.044218986291647555
        thickness: 0.01020776965513805
        pose: {x: 0.020331367394680472, y: -0.07690821025675103, yaw: 2.0084779877906387}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04611041338318655
        size_b: 0.04376940236913259
        thickness: 0.014904709430682084
        pose: {x: 0.09621887782219049, y: 0.10725690058145607, yaw: -2.2132158186675053}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.041899289906427675
        size_b: 0.08599505246984522
        thickness: 0.017142822181334096
        pose: {x: -0.04452279690893163, y: -0.0723749038293452, yaw: 0.6445522689891261}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.053332678661228525
        size_b: 0.07872303832299805
        thickness: 0.014594337171516269
        pose: {x: 0.06626068696962681, y: 0.06283779785402854, yaw: 0.6939690932181732}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06893141530361452
        size_b: 0.050114740516045336
        thickness: 0.01411796015348836
        pose: {x: 0.10838846426829049, y: -0.005061658128229896, yaw: 0.7532692776824015}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0533408149443811
        size_b: 0.049917866303609615
        thickness: 0.01621065325950322
        pose: {x: -0.033114808451195715, y: -0.10315314463390055, yaw: 0.8616651081715245}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07047481540050499
        size_b: 0.045547242928553666
        thickness: 0.019277165177962713
        pose: {x: -0.11986892543635999, y: -0.07080786345624689, yaw: -1.3361820227735932}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.049586013408306685
        size_b: 0.054929937148247496
        thickness: 0.010022503111239325
        pose: {x: 0.1474971766817977, y: -0.020588282177041714, yaw: -2.528738640566494}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07938851277782251
        size_b: 0.07602719365027516
        thickness: 0.01334509037394339
        pose: {x: -0.0535361781904638, y: -0.022253626035583604, yaw: -0.10761213153201199}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08347507930609332
        size_b: 0.06164675575967525
        thickness: 0.011110940417170876
        pose: {x: 0.1173664905685288, y: 0.0350072268616303, yaw: -0.6352165425026839}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.09738542274168513
        size_b: 0.067982330381619
        thickness: 0.015443640982425413
        pose: {x: 0.024860315708314845, y: 0.05701353692530836, yaw: -0.6066597174841482}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04336170493732321
        size_b: 0.07953657848605078
        thickness: 0.01793902300458635
        pose: {x: -0.07700356012594738, y: 0.08593790390381198, yaw: 2.435051619219064}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06088127052372168
        size_b: 0.08005049136376077
        thickness: 0.015160075745188947
        pose: {x: 0.06301163078078645, y: -0.05915268666607268, yaw: 1.5365959618105078}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0955892674428076
        size_b: 0.05757493677323884
        thickness: 0.015508178479210603
        pose: {x: -0.1366664869535613, y: 0.02333640313566626, yaw: 0.5443987632127771}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.05447236336418018
        size_b: 0.09188042451518107
        thickness: 0.013381636375574588
        pose: {x: -0.034674704457010624, y: -0.04168325492847376, yaw: -0.7512117584177052}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04544676275887623
        size_b: 0.07592237546007143
        thickness: 0.01918534082644924
        pose: {x: 0.14215917728838842, y: -0.06542193621889739, yaw: 1.892229962137364}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.07266352712280527
        size_b: 0.08124276685156509
        thickness: 0.014905773567082732
        pose: {x: -0.09388729920562486, y: 0.013326505969829233, yaw: -0.6817368214995247}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.04045381691786599
        size_b: 0.08879623523522348
        thickness: 0.012031089156668548
        pose: {x: 0.0037801238428425976, y: -0.000542292848512621, yaw: -1.212202917135728}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06552412334582407
        size_b: 0.05056811474322228
        thickness: 0.0105124628387266
        pose: {x: 0.15360162201137198, y: -0.02119713730200523, yaw: -2.4685062550543053}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.059109341494301054
        size_b: 0.05934140544803705
        thickness: 0.017608961070488975
        pose: {x: 0.0651900889118528, y: 0.03541403624463907, yaw: 2.485771464767505}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.059370205766883725
        size_b: 0.05557556511322326
        thickness: 0.013627196120461892
        pose: {x: 0.12860422855215733, y: 0.09847896391860522, yaw: -0.7733873612351525}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.08298721296264713
        size_b: 0.046773629806886874
        thickness: 0.018244880571742027
        pose: {x: -0.09744135052159171, y: -0.0980436433645321, yaw: 0.2567213249908664}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09435081279728601
        size_b: 0.08006144648946148
        thickness: 0.016369110620457046
        pose: {x: 0.06208452283833485, y: -0.0879820641843353, yaw: -2.7974831378661875}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05988988874716684
        size_b: 0.08282867476262507
        thickness: 0.018272103349901224
        pose: {x: 0.02105902801013776, y: 0.06260317156792106, yaw: -0.6809956873821048}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0567105507288264
        size_b: 0.09665967189975387
        thickness: 0.017164805343646707
        pose: {x: -0.07940155106681206, y: -0.07118720645014483, yaw: 2.4113371697110395}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05653792212044074
        size_b: 0.05898368933188096
        thickness: 0.011080048858810287
        pose: {x: -0.06573342902232276, y: 0.05504585673559809, yaw: -1.959164435075594}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0707632537911824
        size_b: 0.07531362958635679
        thickness: 0.016492202153661716
        pose: {x: -0.12548878560811777, y: -0.00880484423655184, yaw: -1.3873981343394033}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.052365987026386
        size_b: 0.04670134981480192
        thickness: 0.017255750093844502
        pose: {x: 0.06627691065644611, y: -0.11397112494918923, yaw: -1.7723700405508325}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04611981280043682
        size_b: 0.06403672676082513
        thickness: 0.012698423500462994
        pose: {x: -0.018399424544229964, y: -0.1101256873670331, yaw: -2.175923198712569}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.08065448534309849
        size_b: 0.040985280223678935
        thickness: 0.01746760236972761
        pose: {x: 0.04426140441291093, y: -0.03721599196450369, yaw: 0.6050136970664224}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.04625947246138787
        size_b: 0.04366749099557475
        thickness: 0.01385013861061676
        pose: {x: -0.028796172359287886, y: 0.011066485169435286, yaw: 2.4157866918015696}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0582015955440922
        size_b: 0.051806788495514525
        thickness: 0.012735022065750185
        pose: {x: 0.08931842015768496, y: 0.0398268524107839, yaw: 2.3051377481464757}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.053173269277726885
        size_b: 0.05558884354729781
        thickness: 0.01610961206674025
        pose: {x: -0.14753220392006494, y: 0.0006322856120259956, yaw: 0.323180373970422}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09460391766051832
        size_b: 0.08711512127489243
        thickness: 0.01909601617972464
        pose: {x: -0.09219263140295914, y: -0.06505338032484718, yaw: -2.313761343239925}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08800492859909034
        size_b: 0.0745368389492849
        thickness: 0.01662459901258714
        pose: {x: 0.051194052304803506, y: -0.03211159589650245, yaw: 1.956345485420056}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04344426224196257
        size_b: 0.09284764264366956
        thickness: 0.017781453693285813
        pose: {x: 0.007495687811528762, y: 0.09625759465630526, yaw: 3.0806189901806063}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04496854064806071
        size_b: 0.04854304919758881
        thickness: 0.01541490935138709
        pose: {x: 0.05574680552422498, y: 0.11505984486623028, yaw: 2.917709947680076}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04878047924868418
        size_b: 0.0935453488506083
        thickness: 0.013042148790088548
        pose: {x: -0.04850882172589083, y: 0.032439843964742116, yaw: -1.77722823858992}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.041376526296438336
        size_b: 0.05009606042699714
        thickness: 0.015098400709454843
        pose: {x: 0.1437794941224371, y: 0.047420361161112146, yaw: 2.4607586579248606}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.0438417996265756
        size_b: 0.09606414165900484
        thickness: 0.0112174735100624
        pose: {x: 0.045189265378795834, y: 0.05203498372166787, yaw: 1.969411072863343}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.041134460460243674
        size_b: 0.07411213605451519
        thickness: 0.011591940601747569
        pose: {x: -0.08763895922539004, y: 0.06942342112691574, yaw: -3.066990513172594}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.08775853956610864
        size_b: 0.06549661063524045
        thickness: 0.01725499707304589
        pose: {x: 0.013461407962120114, y: 0.06901295108405531, yaw: -2.0207401149447546}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.07772894238509576
        size_b: 0.06371875986384024
        thickness: 0.015080075111463422
        pose: {x: -0.015590738083645583, y: -0.08119664611756156, yaw: 0.6338072182297307}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06562394551382855
        size_b: 0.07126002648992624
        thickness: 0.01767353511241312
        pose: {x: 0.15040967916295864, y: 0.04311787452095622, yaw: -0.3124686727356991}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04194990600284546
        size_b: 0.08165803340955406
        thickness: 0.01997674988930439
        pose: {x: -0.11487722264263073, y: -0.06296999983145311, yaw: 0.43318259689006755}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06773412643541311
        size_b: 0.07942512148620054
        thickness: 0.01836172253078295
        pose: {x: -0.11292626704802286, y: 0.095840127670617, yaw: 0.7713502159909922}
        target: true
        density: 700.0
      - shape: hexagon
        size_a: 0.05124938436565564
        size_b: 0.06281611100203172
        thickness: 0.01158297780173005
        pose: {x: -0.07412822536439354, y: -0.007088206505163092, yaw: -1.5548553024910983}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.043889492889385595
        size_b: 0.059579285403172755
        thickness: 0.01370929425524212
        pose: {x: 0.10391646356119547, y: -0.07167010197114974, yaw: -2.410475237864814}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05108068050076937
        size_b: 0.050263414871398404
        thickness: 0.01811601151831909
        pose: {x: 0.008889021024142602, y: -0.007701628502623931, yaw: 3.0968508453783716}
        target: false
        density: 700.0
      - shape: trapezoid
        size_a: 0.0752937299393241
        size_b: 0.048263227780360934
        thickness: 0.012980912571345026
        pose: {x: 0.07475666247837712, y: -0.00952681383537804, yaw: 0.9972987204198853}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: hexagon
        size_a: 0.06517181450653638
        size_b: 0.07622275846407665
        thickness: 0.014642350995423516
        pose: {x: -0.0753534617885935, y: -0.035232748851496576, yaw: 0.10400280191586209}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.051907403401876114
        size_b: 0.06249364012158787
        thickness: 0.011998064858098012
        pose: {x: 0.13029209751739854, y: -0.10977604722558532, yaw: -1.3285992129141015}
        target: false
        density: 700.0
      - shape: hexagon
        size_a: 0.07927301332606401
        size_b: 0.09456107033527689
        thickness: 0.016884948183672345
        pose: {x: -0.05606366761438711, y: 0.06276538352937225, yaw: -0.8111877986920546}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08862788794306259
        size_b: 0.07279520103968345
        thickness: 0.013992774831169823
        pose: {x: 0.0030707919418325735, y: 0.023278638819645675, yaw: 1.3950086811139748}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06054792289707171
        size_b: 0.04041831677601791
        thickness: 0.012667506059020506
        pose: {x: -0.12729363382443598, y: 0.09020388294919202, yaw: -2.1140212963712255}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09255148112140149
        size_b: 0.06414997891570906
        thickness: 0.014291436714428245
        pose: {x: 0.11910494867633228, y: -0.021958603191292794, yaw: 1.0032640449577954}
        target: true
        density: 700.0
      - shape: trapezoid
        size_a: 0.04723959596799087
        size_b: 0.045133505350618816
        thickness: 0.012970248626324291
        pose: {x: -0.06960242918428282, y: -0.10132108556108255, yaw: 2.9167139552931127}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04353149214164129
        size_b: 0.06537553176380931
        thickness: 0.01171654133349678
        pose: {x: 0.07723490402412234, y: 0.08060933803101317, yaw: -0.30977386338170376}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04937728875757725
        size_b: 0.0802242385456703
        thickness: 0.01645186394307698
        pose: {x: -0.0010944461267042016, y: -0.04321572504181914, yaw: -0.6322350204564517}
        target: true
        density: 700.0
