suite: r6
version: 1
seed: 1006
generator: "make_suites v1: random_scene(n_objects=6, n_targets=2, shapes=default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05310590028946058
        size_b: 0.09973024004480195
        thickness: 0.01550066451695576
        pose: {x: -0.03783990616418334, y: -0.1116862250548287, yaw: -2.0952412545036823}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0840252238611188
        size_b: 0.09065220633435458
        thickness: 0.012465059979646718
        pose: {x: 0.05142052086233723, y: 0.007048754521740919, yaw: -0.22263580941630412}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07434140460714007
        size_b: 0.0556057311565306
        thickness: 0.015102479897625165
        pose: {x: 0.07987531146127799, y: -0.06701119789336767, yaw: 2.825337216424586}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042373456264542336
        size_b: 0.04650262346419946
        thickness: 0.012573146793301576
        pose: {x: 0.10450638291260564, y: -0.11348732199708547, yaw: -2.2324511637000444}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05453165484545643
        size_b: 0.07148117068644459
        thickness: 0.017118078174162728
        pose: {x: -0.018017316992125387, y: 0.042767387193566264, yaw: 1.1998772101813788}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04101488140682838
        size_b: 0.057833923543911786
        thickness: 0.010072922882269478
        pose: {x: 0.1274573216617461, y: 0.031680541583564786, yaw: -2.054498598703444}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08952693395288441
        size_b: 0.08674964859429071
        thickness: 0.011499675645706187
        pose: {x: 0.06441149982372713, y: 0.10320771146375593, yaw: -1.7349735612140518}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.046412950852285
        size_b: 0.0942157408231524
        thickness: 0.01782403543206257
        pose: {x: -0.11872397486992711, y: -0.068026950010261, yaw: 2.0115624432765706}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.047856443218043096
        size_b: 0.07553166749219531
        thickness: 0.015734352377937494
        pose: {x: 0.038606738179805034, y: -0.08835672520839694, yaw: 0.5247471240118857}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04289350073132563
        size_b: 0.0658769601300995
        thickness: 0.01656903363951886
        pose: {x: 0.14893694632501678, y: 0.057621624177501024, yaw: -2.813480485766864}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04063681324795724
        size_b: 0.04243662987293765
        thickness: 0.017523668370572176
        pose: {x: -0.029100281496340502, y: -0.10831375722316061, yaw: 0.03110436881070955}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.040029643618499984
        size_b: 0.05348789177654843
        thickness: 0.013844327410533494
        pose: {x: 0.08875988334289212, y: -0.06079762185119006, yaw: -0.6845986773029833}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07975750673098808
        size_b: 0.0563568621788855
        thickness: 0.01644433553892115
        pose: {x: -0.06775245410414375, y: -0.07572223289558574, yaw: 1.503469734500169}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047951065803798376
        size_b: 0.06300241522175329
        thickness: 0.017637301075747812
        pose: {x: -0.014485328746014436, y: 0.05413709240646411, yaw: 1.7178484618017498}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07178144134428044
        size_b: 0.09951625823656828
        thickness: 0.018918199838582735
        pose: {x: 0.05595784124413397, y: 0.03271963782270951, yaw: 0.855871718728844}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09782267375824602
        size_b: 0.07801592409116545
        thickness: 0.018843427018000673
        pose: {x: 0.11846448279072783, y: -0.0751985577917009, yaw: -1.8050944980733252}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048844026007783835
        size_b: 0.09178548962972152
        thickness: 0.018982955203923513
        pose: {x: 0.14999064209363974, y: -0.017310269615415652, yaw: 1.6246923160618918}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06057235575081084
        size_b: 0.06360448493131486
        thickness: 0.011256647831819289
        pose: {x: -0.1398510524655909, y: -0.04149745369864606, yaw: -2.412470872925452}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09465192551082341
        size_b: 0.09837602860562306
        thickness: 0.011155584334479732
        pose: {x: -0.1080315338478783, y: -0.09128724222509083, yaw: -2.1113820461491657}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0461943108627046
        size_b: 0.040007308138543377
        thickness: 0.010505331074168208
        pose: {x: 0.01190485075453307, y: -0.008405271425745209, yaw: 2.0749854189920045}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09475183060920292
        size_b: 0.06592071990256604
        thickness: 0.018170654111068045
        pose: {x: 0.13348202326332828, y: 0.011871261129196564, yaw: 1.986487525711869}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.059771041795745654
        size_b: 0.09898709433550743
        thickness: 0.018655844814001475
        pose: {x: -0.05779463794733984, y: -0.031479977660167996, yaw: -1.8209056901397112}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04318222982271061
        size_b: 0.07718907738141678
        thickness: 0.015655267440591043
        pose: {x: 0.05527129757762533, y: 0.05085009647885644, yaw: 3.079408241643807}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06401585181373737
        size_b: 0.07569818325151442
        thickness: 0.018588631481165952
        pose: {x: -0.07450357165278963, y: 0.06888393399624762, yaw: -2.0800481833642643}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06306614742701472
        size_b: 0.06079734147649608
        thickness: 0.01196503265483919
        pose: {x: -0.07115926736003027, y: 0.10245659154338516, yaw: 3.036579780442425}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08995205018211311
        size_b: 0.05967923606553566
        thickness: 0.011438118243751072
        pose: {x: -0.13279092425355027, y: 0.03812706171721034, yaw: -1.3828409146512697}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.047833110645555794
        size_b: 0.08799510111305052
        thickness: 0.010813177458208659
        pose: {x: -0.0636084052887257, y: -0.10811702258872109, yaw: 0.02754986489951916}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08256126571228925
        size_b: 0.07793658739996862
        thickness: 0.018735253938201774
        pose: {x: 0.11832170878846224, y: -0.024923935023039537, yaw: -2.8563595480203796}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07567191346026185
        size_b: 0.05483274076440546
        thickness: 0.013553921483397685
        pose: {x: -0.003960632518926088, y: -0.09115809492516355, yaw: 0.5337546666694304}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.041085040222693305
        size_b: 0.062461177342464966
        thickness: 0.01991101350141051
        pose: {x: -0.03403847778223362, y: 0.020454655194014987, yaw: 2.7361804404285186}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07650088717138159
        size_b: 0.057119143801165624
        thickness: 0.014953385190606728
        pose: {x: 0.09531044143888032, y: -0.09783157926328674, yaw: 0.9567086831150302}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08684018560737852
        size_b: 0.0961247646493378
        thickness: 0.0192369164401911
        pose: {x: -0.020561679218212975, y: -0.07458937605741851, yaw: -1.1969913016906188}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.048132504511289725
        size_b: 0.07283779322716608
        thickness: 0.017038921509862193
        pose: {x: 0.016034149743667986, y: 0.0025322403219852907, yaw: 1.9041936009308742}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08032730041717254
        size_b: 0.08959353570882439
        thickness: 0.01399577129236466
        pose: {x: -0.09491889875577018, y: 0.016239444236502643, yaw: 1.8718469458332683}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.050884475496797144
        size_b: 0.04741406943607697
        thickness: 0.01827223682058183
        pose: {x: 0.09537821692258255, y: 0.07762547351333282, yaw: 1.0031132776534806}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06324492961691659
        size_b: 0.0402594119055107
        thickness: 0.013225535318310533
        pose: {x: -0.07355799560648685, y: 0.09755283162127515, yaw: 1.7573635665980705}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08265004870185952
        size_b: 0.04414264072824558
        thickness: 0.01984460974732174
        pose: {x: -0.1328890368101835, y: 0.06668100649731115, yaw: -1.988086563625058}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09664926338089758
        size_b: 0.09190265333056408
        thickness: 0.013073460523771537
        pose: {x: 0.06859466531501665, y: -0.06543669265740418, yaw: -0.09925515490198311}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07822240387907733
        size_b: 0.05566801665223846
        thickness: 0.013064005180173005
        pose: {x: -0.09532224849807878, y: -0.02589126214073821, yaw: 0.6130323746376147}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08953639327505812
        size_b: 0.04073451751765575
        thickness: 0.019635494541175413
        pose: {x: 0.04649450412037248, y: 0.019596688098663273, yaw: 1.4759059023515935}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04880719774237852
        size_b: 0.06072613743653296
        thickness: 0.017669499930862757
        pose: {x: -0.1096496548149929, y: -0.11261063608517671, yaw: -1.896421780223219}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06650895938207407
        size_b: 0.07001285508164198
        thickness: 0.01690969886467597
        pose: {x: 0.13319644967366204, y: 0.07125220046865238, yaw: 1.6013554013055185}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0636376835545496
        size_b: 0.07662184923909535
        thickness: 0.011944316685900106
        pose: {x: 0.07048365685254124, y: -0.008677330794341881, yaw: 0.6814609275924877}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07683268086745068
        size_b: 0.048400311609291424
        thickness: 0.014829628571946
        pose: {x: 0.1449073580812382, y: -0.020217634518303607, yaw: -1.0690728875533537}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09701267715242834
        size_b: 0.053847531879035855
        thickness: 0.013563223735737064
        pose: {x: -0.09905918981846971, y: 0.08964091445120251, yaw: -1.556853618593623}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05465445375781779
        size_b: 0.0561599819018732
        thickness: 0.014074218471392081
        pose: {x: 0.08744635966315548, y: -0.09909957118266939, yaw: -1.054869964934816}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09304311586265131
        size_b: 0.06027351284164606
        thickness: 0.016037587797161766
        pose: {x: 0.03207705274419581, y: 0.09220538865920119, yaw: -1.838557775384773}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06369778949969822
        size_b: 0.08547261971653121
        thickness: 0.015204162508335907
        pose: {x: -0.06270240488187874, y: -0.08229906249070933, yaw: -0.5650267200072676}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05051032869564177
        size_b: 0.06257627352713148
        thickness: 0.015265070655087764
        pose: {x: -0.0215594641514662, y: -0.010790100890123805, yaw: -2.6976114980139005}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07196757975905511
        size_b: 0.06999611925674308
        thickness: 0.014380265599312478
        pose: {x: 0.13777210360837724, y: -0.05494742508695162, yaw: 0.8060301723764032}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.052404056649362575
        size_b: 0.09146363728986404
        thickness: 0.01883244510628722
        pose: {x: -0.09194400064712004, y: 0.04973134487158076, yaw: -1.372198475196201}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0665121811442251
        size_b: 0.0427298343101384
        thickness: 0.015948059580031017
        pose: {x: -0.027276131306485485, y: 0.09621409761804073, yaw: -0.9557627223221234}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09441512572480223
        size_b: 0.041669696255870275
        thickness: 0.016425746170994453
        pose: {x: -0.050724639294310814, y: -0.06113048347497968, yaw: 2.441811884883575}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0939203412208285
        size_b: 0.07333064570231448
        thickness: 0.01632222198079832
        pose: {x: 0.05461264256513393, y: -0.0416725440357235, yaw: 1.6051105252569267}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09754696941980215
        size_b: 0.05197431765322293
        thickness: 0.015909862690740767
        pose: {x: -0.0578925577843199, y: -0.060878982320854716, yaw: 2.924273569902418}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.058907278816331156
        size_b: 0.050885158529438534
        thickness: 0.01367839766597568
        pose: {x: 0.052998002492768925, y: -0.04198079078204306, yaw: 2.9686856332853253}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0705441562290119
        size_b: 0.051588300270797145
        thickness: 0.015624783565936586
        pose: {x: -0.11598057904920189, y: 0.029540015181083012, yaw: -2.0918301332817384}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08035297330637006
        size_b: 0.05962727411317129
        thickness: 0.01752540186358443
        pose: {x: 0.13780349826776442, y: 0.02666730227844566, yaw: -2.839603747594751}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0560460428117545
        size_b: 0.09402679651142971
        thickness: 0.015095545728156549
        pose: {x: -0.04871351772769106, y: 0.06932198315486943, yaw: -0.5167786055682719}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06497648562584091
        size_b: 0.0669330556535342
        thickness: 0.01743331799152817
        pose: {x: 0.08301340520876313, y: 0.0568293480093445, yaw: -1.7860535839433729}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04214309182081514
        size_b: 0.07810998690129861
        thickness: 0.01071202317325209
        pose: {x: -0.1174406694029874, y: 0.11822109586345675, yaw: 0.2796112223189957}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06972164430278482
        size_b: 0.052471734750623
        thickness: 0.01616581202363334
        pose: {x: -0.007402533576343989, y: -0.030048009496109793, yaw: 2.3812849876593445}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.043747029386001286
        size_b: 0.0996752690659933
        thickness: 0.016513201473106396
        pose: {x: 0.10387224237822343, y: 0.046548648963462363, yaw: -2.8949819821392135}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07026642599233332
        size_b: 0.05071364692776813
        thickness: 0.015435890834147793
        pose: {x: 0.10770730494423922, y: -0.0758836043300378, yaw: 2.712258021508034}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05346974917328659
        size_b: 0.0885895960107014
        thickness: 0.010519292410036395
        pose: {x: 0.029762026651399792, y: 0.07481903907477139, yaw: 2.7001631626676055}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06484099201151267
        size_b: 0.05020434672206457
        thickness: 0.013020478895901202
        pose: {x: 0.03314243331011005, y: -0.08608464355992798, yaw: -3.0051737689696933}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0638507954315529
        size_b: 0.09260177660665053
        thickness: 0.013829905147256313
        pose: {x: 0.0653456680666572, y: 0.0862215864157336, yaw: 0.08693084794604822}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09425984257393716
        size_b: 0.08775462251793953
        thickness: 0.01420777179516575
        pose: {x: -0.1187942292190545, y: 0.06558875816920284, yaw: 2.0687204347425716}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0715792163028672
        size_b: 0.06477659309551255
        thickness: 0.019685605146982116
        pose: {x: 0.11172875834437004, y: -0.06586988596057516, yaw: 1.0651602877647353}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07763267802494876
        size_b: 0.07487892742601869
        thickness: 0.010135034589515896
        pose: {x: -0.07248578505022864, y: -0.07933228799006417, yaw: 1.3616777805906288}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06600188036006913
        size_b: 0.08143938448212726
        thickness: 0.01825068346634167
        pose: {x: -0.1618115357609003, y: -0.03459355847228236, yaw: 2.463079094009321}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045053781153146635
        size_b: 0.08648672234324241
        thickness: 0.01465850307449005
        pose: {x: -0.0919818735985423, y: -0.01386408929375782, yaw: 0.5120733058800191}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05381456394927013
        size_b: 0.06281183989346405
        thickness: 0.012459727538226259
        pose: {x: 0.10185975318209253, y: 0.04781397271496751, yaw: -0.9696026786041121}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0722968679564492
        size_b: 0.04110185759831989
        thickness: 0.018193599723404508
        pose: {x: -0.10894228449396795, y: 0.06851999859709931, yaw: -1.7978039268452082}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08534706966816244
        size_b: 0.05889950888641153
        thickness: 0.012628848377851448
        pose: {x: -0.12898185555393044, y: -0.04623723679397937, yaw: 0.6083755520948775}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08995746487452935
        size_b: 0.06878500835649462
        thickness: 0.010680797422305469
        pose: {x: 0.040541312904496085, y: -0.009663092039581683, yaw: 1.7891993730336742}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07799235712555685
        size_b: 0.07898472076069861
        thickness: 0.014226598649094969
        pose: {x: -0.027646918313529556, y: -0.07328593924351677, yaw: 2.526262759545456}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07497224200569502
        size_b: 0.0781887040800674
        thickness: 0.01796162566912355
        pose: {x: -0.006899577250157662, y: 0.09515703648858972, yaw: -2.3090340603755783}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04870690492605432
        size_b: 0.06593131476717674
        thickness: 0.01748073998585833
        pose: {x: 0.04407450788424683, y: 0.06195077394018844, yaw: 2.1452155221896687}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07977684189999237
        size_b: 0.07285259218963563
        thickness: 0.013905698870177587
        pose: {x: -0.03577710735713918, y: 0.061326567773986124, yaw: 1.0852290199129415}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04403743847443181
        size_b: 0.04997972253656575
        thickness: 0.012446727141336749
        pose: {x: 0.047209306482459384, y: -0.001416438042763063, yaw: 1.6636461569376282}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0681459946127308
        size_b: 0.0821848328934347
        thickness: 0.019543434488450778
        pose: {x: -0.03932912091035648, y: -0.09190592722933444, yaw: 2.4014604953619836}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050478172329367334
        size_b: 0.07993052254789265
        thickness: 0.010499972841761766
        pose: {x: 0.12875013784023717, y: -0.09071890207553146, yaw: 0.8013491341602315}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0643192938857135
        size_b: 0.09465032177998933
        thickness: 0.016755658045535967
        pose: {x: -0.11411915336081728, y: -0.08137974980237472, yaw: -0.16470032505108723}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07570263244106909
        size_b: 0.08458589271101158
        thickness: 0.01333207633845767
        pose: {x: -0.13225550768987832, y: 0.07664303613420767, yaw: -3.031412080176025}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04778240492494936
        size_b: 0.04214998250761292
        thickness: 0.018972355760979002
        pose: {x: -0.07950385588295722, y: 0.013788505835151482, yaw: 1.8004424675778576}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09452784105954182
        size_b: 0.044007591991490055
        thickness: 0.019331782491203688
        pose: {x: 0.03667484786778444, y: -0.004584615300896155, yaw: 2.2625448645936785}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06931241201584026
        size_b: 0.05183145744982211
        thickness: 0.019183905878271127
        pose: {x: -0.019170314168502234, y: -0.10592151684627296, yaw: 1.89813182628816}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05483637407600394
        size_b: 0.05008084362980106
        thickness: 0.018346862004745702
        pose: {x: 0.14599121827893533, y: -0.062077197179123925, yaw: -1.3980902164512372}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07590057172015882
        size_b: 0.07502462185648942
        thickness: 0.018281069293647104
        pose: {x: 0.06501468788004325, y: -0.09109538331185757, yaw: -2.5579976890113043}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04109327875667163
        size_b: 0.051767035063921066
        thickness: 0.01865406975700821
        pose: {x: 0.07511732748540725, y: 0.012683973626439832, yaw: 2.8150062424482556}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08025741356945365
        size_b: 0.08378450587288394
        thickness: 0.015286761156759171
        pose: {x: -0.04055394497731221, y: 0.0072478152703278065, yaw: 0.589743846171559}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06224892350677952
        size_b: 0.09157048452399824
        thickness: 0.018618380374753603
        pose: {x: 0.004188002287244169, y: 0.07776425848736757, yaw: 1.9876909079978473}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07193181320409076
        size_b: 0.09342535575788412
        thickness: 0.012841930548906326
        pose: {x: -0.10461429821022471, y: 0.05540044953008308, yaw: -2.858419735571922}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07739663343772606
        size_b: 0.09545187909974326
        thickness: 0.01364906487730761
        pose: {x: 0.10811238993883135, y: -0.04793105246893986, yaw: 2.302821807652112}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.042724015013219985
        size_b: 0.07718944531589736
        thickness: 0.017667276077557942
        pose: {x: -0.09870235944741314, y: -0.06333476088793324, yaw: -2.015215297569374}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06185651193726135
        size_b: 0.09801609647235564
        thickness: 0.0131505112292287
        pose: {x: 0.1051917268916576, y: 0.026864719047243746, yaw: 0.6655912902672316}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09317114622021383
        size_b: 0.09766927627070841
        thickness: 0.01838594660460814
        pose: {x: 0.010772574827460135, y: -0.04186547747649612, yaw: 1.6727904025515583}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07210157339497564
        size_b: 0.04296436264529711
        thickness: 0.01482062267775513
        pose: {x: 0.10012686525011047, y: 0.09082164097962409, yaw: -0.397798949405312}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0974635083255704
        size_b: 0.09937283143765013
        thickness: 0.010297649067761571
        pose: {x: -0.020269882679721102, y: 0.0675722430982302, yaw: 0.9723894637479633}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.045189749349574704
        size_b: 0.0724132436346576
        thickness: 0.01600820285705982
        pose: {x: 0.14784071239822913, y: -0.08721458674328927, yaw: -1.8219896795782198}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08326126961714582
        size_b: 0.05672415172484331
        thickness: 0.019587671205444766
        pose: {x: -0.10898475164046123, y: 0.004440010895228108, yaw: 1.9701123527810855}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05591198290341222
        size_b: 0.04319107869413353
        thickness: 0.010640283868334299
        pose: {x: 0.11541248520933764, y: -0.0062749397039961186, yaw: -2.505840818405937}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08785985155722635
        size_b: 0.04958987166607757
        thickness: 0.01849591191577269
        pose: {x: 0.029901392671019544, y: -0.006261090818531517, yaw: -1.5744551124530297}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.076472059023738
        size_b: 0.0571665653840973
        thickness: 0.0187784068922736
        pose: {x: 0.1163899668014304, y: -0.09706520045819833, yaw: 1.0144432364305658}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.048557048775409284
        size_b: 0.08213827695194745
        thickness: 0.012878737297196772
        pose: {x: 0.10873810882405319, y: 0.07631567075450635, yaw: -1.5396303213601044}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06261429186615489
        size_b: 0.06491986803778194
        thickness: 0.018184384964781204
        pose: {x: -0.04518944559680138, y: 0.03519070874516872, yaw: 0.1424729924800232}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05109646844026672
        size_b: 0.05533440230356493
        thickness: 0.012853123538393666
        pose: {x: -0.10953841780600679, y: 0.043548402141770554, yaw: -2.8511303725398007}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.058349317633294075
        size_b: 0.0647519085181806
        thickness: 0.01696791498572828
        pose: {x: 0.16058464968666977, y: -0.008540661494854496, yaw: -0.5912994552735875}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04053916603648334
        size_b: 0.04827181014666664
        thickness: 0.01994916679922967
        pose: {x: 0.10622530019338969, y: -0.10170003315461294, yaw: 2.7402048610825123}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09432102555875935
        size_b: 0.07735235023242162
        thickness: 0.015798696170493155
        pose: {x: 0.11709261364317106, y: 0.0804047859378195, yaw: -2.000917283263968}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07592730071166891
        size_b: 0.05338740800257136
        thickness: 0.017711007900384542
        pose: {x: -0.14066057417366154, y: 0.013643278813126436, yaw: -1.218424424174224}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06678849449156762
        size_b: 0.08444537214337983
        thickness: 0.014989990083519453
        pose: {x: -0.024181070828415363, y: 0.0999459623827437, yaw: 1.4922827321843561}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06471430883731376
        size_b: 0.0627984532742161
        thickness: 0.012116544265784988
        pose: {x: 0.01575828572316401, y: 0.019179762031809267, yaw: 0.1459557536162288}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.060953978228089394
        size_b: 0.07674996065768569
        thickness: 0.014065798996183475
        pose: {x: -0.031937517818540484, y: 0.09347878893328737, yaw: 0.2835098870703705}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07086602406103433
        size_b: 0.05742492535517195
        thickness: 0.014449099344344365
        pose: {x: -0.14510621439920088, y: 0.052294772879548757, yaw: 0.14165008140426805}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08310811742936139
        size_b: 0.04785226089999961
        thickness: 0.011173016784171996
        pose: {x: 0.10141254543388398, y: -0.08921027807241277, yaw: -0.8471587021280569}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08322489305432214
        size_b: 0.07201821303558648
        thickness: 0.018288651416083896
        pose: {x: 0.059402701481826525, y: 0.08117947842347803, yaw: -0.36061823312607855}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07000118463247673
        size_b: 0.04033426506997306
        thickness: 0.018351290992534505
        pose: {x: -0.053014584447412694, y: 0.023846214453132036, yaw: 2.8614473455831426}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.060747482272903275
        size_b: 0.07347176180427248
        thickness: 0.015530562308993622
        pose: {x: -0.09884466699852952, y: -0.09989010682364638, yaw: -1.2889439670828688}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08866132094991455
        size_b: 0.0879209634738349
        thickness: 0.013896911578630914
        pose: {x: 0.005242129177978477, y: -0.03769741975530659, yaw: -1.1043496775953416}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05323979710980874
        size_b: 0.07516312542677601
        thickness: 0.017211246057382876
        pose: {x: -0.12162320391538481, y: 0.08702258329285856, yaw: -2.5866808073598673}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050674925294687465
        size_b: 0.08722357670590855
        thickness: 0.013331675590760926
        pose: {x: -0.0916089681339494, y: -0.06149442156371815, yaw: -1.9185586793341036}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08381105456370322
        size_b: 0.09746969569316735
        thickness: 0.016347102651888726
        pose: {x: 0.12860753731665123, y: -0.06012334192626552, yaw: 1.9327009236659443}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09702176004489421
        size_b: 0.07903233232627546
        thickness: 0.014149879201123098
        pose: {x: 0.05454001035442124, y: 0.048281640280644245, yaw: 2.2162747772360545}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05737374376070549
        size_b: 0.0773931509534857
        thickness: 0.01994091659672241
        pose: {x: -0.05996656933610975, y: 0.051104907213219475, yaw: -1.7004826738700167}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0592245479012775
        size_b: 0.07883869884345587
        thickness: 0.014506290969786347
        pose: {x: -0.05723557943453282, y: 0.0477944363935994, yaw: 1.3892049976327456}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.054758061674702485
        size_b: 0.06232254032567674
        thickness: 0.012125041403271149
        pose: {x: 0.03921097383943409, y: 0.08291019380261214, yaw: 1.7135776302249486}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09021885137767346
        size_b: 0.06247162103747339
        thickness: 0.015876220024795072
        pose: {x: -0.08044946484949453, y: -0.043191392641762416, yaw: -1.6947236597008082}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05071670605701749
        size_b: 0.07108727236247177
        thickness: 0.017495088047056025
        pose: {x: 0.09566645230004109, y: 0.044382915058559125, yaw: 0.557779334942683}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0667851658444072
        size_b: 0.08491518766315954
        thickness: 0.010992453308815642
        pose: {x: -0.024197744761274315, y: -0.07120759969430789, yaw: -0.6395946201228364}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.041849762757425135
        size_b: 0.08415794164553651
        thickness: 0.011647566760981705
        pose: {x: 0.08034952257428443, y: -0.04891719923733752, yaw: -1.1197877066767252}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08452708678805565
        size_b: 0.07537352287618737
        thickness: 0.014737753387558429
        pose: {x: -0.027053112508328037, y: 0.0850587588536838, yaw: -2.642379291746477}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08255065207955496
        size_b: 0.09360955798093377
        thickness: 0.011839779444785665
        pose: {x: 0.11003633336530308, y: 0.05602554536087473, yaw: -2.722828981855858}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07769997332442377
        size_b: 0.06195683152491424
        thickness: 0.01699351869654987
        pose: {x: -0.04691320330374735, y: -0.0908859895336245, yaw: -2.9931354977463314}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07707731735511938
        size_b: 0.09342961640960323
        thickness: 0.01344614684434225
        pose: {x: -0.1157902889987344, y: -0.02517259114647856, yaw: 3.019455346369475}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07890327424863466
        size_b: 0.08446772431091647
        thickness: 0.017592160358080842
        pose: {x: 0.05191157082230727, y: -0.03877401495366645, yaw: 0.4469025364913928}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04758733276649346
        size_b: 0.09448117796287506
        thickness: 0.017964926312246637
        pose: {x: -0.08874332897979513, y: 0.04203491863176609, yaw: 2.618844026481079}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06748504036638381
        size_b: 0.045272173537127605
        thickness: 0.016583100162386077
        pose: {x: 0.004259611475992409, y: 0.036774398547558096, yaw: -1.427972638014752}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08836023288315265
        size_b: 0.05703368075112543
        thickness: 0.018179025293882503
        pose: {x: -0.06910273293027822, y: -0.013699441397191509, yaw: -2.736307909559517}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08812884070938168
        size_b: 0.056655429182574504
        thickness: 0.01832587776980303
        pose: {x: 0.07571772068762664, y: 0.039847608480804125, yaw: 2.1328363259691763}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05422828569032727
        size_b: 0.09327113187274683
        thickness: 0.016778091819545628
        pose: {x: -0.10113181188573535, y: 0.06884700262470411, yaw: 0.09509925512003736}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0852573128541238
        size_b: 0.055188667161596344
        thickness: 0.014833884982006154
        pose: {x: 0.019461516021180986, y: -0.04728670625976408, yaw: -1.5692869306304935}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09662693706934054
        size_b: 0.06516660062753313
        thickness: 0.017810550654259856
        pose: {x: 0.09576762952327192, y: -0.071831546339344, yaw: -0.4004816337734525}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09726912733287278
        size_b: 0.05566293264422224
        thickness: 0.01821208345993406
        pose: {x: 0.11369264318336555, y: -0.09563037497782617, yaw: 2.9438070559872154}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.089538922321895
        size_b: 0.08929673625974557
        thickness: 0.01772005826360394
        pose: {x: -0.036442673563666844, y: -0.005816051236290504, yaw: -2.8933298007961765}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07252154451313811
        size_b: 0.06958256023970351
        thickness: 0.01367825496463754
        pose: {x: 0.01527850896929328, y: 0.10250029054502527, yaw: 0.7079368823402552}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06972691407718165
        size_b: 0.08941180699845887
        thickness: 0.011061134702409891
        pose: {x: -0.05044541184321508, y: 0.09369811828448757, yaw: 2.762112502439865}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04846939184081293
        size_b: 0.048630445406434304
        thickness: 0.013723529319418653
        pose: {x: 0.129267954775073, y: 0.07576113476753496, yaw: 0.49589981126390237}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04819704408241951
        size_b: 0.046195300600902496
        thickness: 0.017005176507766243
        pose: {x: 0.08495126149471824, y: -0.015986769394128186, yaw: 0.7808085932873525}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07585701293986263
        size_b: 0.040404777151579196
        thickness: 0.013349091913012378
        pose: {x: -0.057821317533925776, y: 0.09586495970843198, yaw: 1.7760965914429043}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.041538462510213946
        size_b: 0.07597650337192734
        thickness: 0.015961938305447215
        pose: {x: -0.15972022545697678, y: -0.060244033209395836, yaw: 0.15742867351765}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.062446096891523785
        size_b: 0.09383235958818031
        thickness: 0.01078193293383261
        pose: {x: -0.10398121346760683, y: 0.01786238341926466, yaw: 1.4882891964565914}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04319424177915305
        size_b: 0.062253962348963326
        thickness: 0.012003311899213113
        pose: {x: 0.08477876899010364, y: -0.09293233129507655, yaw: -0.9359231459650816}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07727410098749173
        size_b: 0.046086558578020624
        thickness: 0.019092141819542587
        pose: {x: -0.021576879427295054, y: -0.04035841739213143, yaw: -2.453011778538937}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08594072268322075
        size_b: 0.07756959774890149
        thickness: 0.012152252263781357
        pose: {x: 0.05687982315189255, y: 0.05113596008489335, yaw: 1.190185793632879}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.056467251619691114
        size_b: 0.06198709721659075
        thickness: 0.016434275778006005
        pose: {x: 0.008602483554927792, y: -0.09814645595837768, yaw: -2.821123292174688}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08605017466998824
        size_b: 0.042551608124154205
        thickness: 0.012654510444559668
        pose: {x: -0.05233846393629557, y: 0.005321830185490095, yaw: 1.9267191095306053}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08149239775882257
        size_b: 0.04413455220741964
        thickness: 0.017959600829261745
        pose: {x: -0.018528572004387456, y: 0.09191292887096492, yaw: -1.083838262700048}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06709467616991124
        size_b: 0.05353952120231235
        thickness: 0.012889147405102146
        pose: {x: 0.12067100444297099, y: -0.04320225210185198, yaw: 0.15684006519011806}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08799485453793239
        size_b: 0.07051783423743507
        thickness: 0.01837895534497133
        pose: {x: 0.0551195985362577, y: -0.003617163115418015, yaw: 0.14848311818477677}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04775042378282638
        size_b: 0.08983806635749861
        thickness: 0.015474616563330622
        pose: {x: -0.13346144459900197, y: 0.005290052735426598, yaw: -2.689884571190558}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09521180456680983
        size_b: 0.06294043681822753
        thickness: 0.016287161683076774
        pose: {x: 0.07413315904264409, y: 0.03122968417344646, yaw: -1.1311880976392747}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0470522704635821
        size_b: 0.05715058864555362
        thickness: 0.01717357048734415
        pose: {x: 0.0156286560903503, y: -0.06576630083683815, yaw: -0.13097571654275564}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05184948374613279
        size_b: 0.06398330972224392
        thickness: 0.013584686363388897
        pose: {x: 0.107167032102462, y: -0.0775109653064204, yaw: 2.803625669564058}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0613502775883374
        size_b: 0.041125453628663086
        thickness: 0.019227007091844345
        pose: {x: -0.010432490034896769, y: 0.003253269087263866, yaw: 1.653453182934653}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0730524463498487
        size_b: 0.07878551718754319
        thickness: 0.010979610680330997
        pose: {x: 0.012947361251258782, y: 0.09224141245614634, yaw: 3.115133715842018}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0466994924500101
        size_b: 0.08211120029107882
        thickness: 0.015383842547880298
        pose: {x: -0.07089822132719202, y: -0.08068004230958925, yaw: -1.0856497997764198}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.049023294864493916
        size_b: 0.04287777683923112
        thickness: 0.016932130710057003
        pose: {x: 0.10933603902364267, y: 0.08657475307053933, yaw: -2.098126640835374}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.060300187248421816
        size_b: 0.058391984910426895
        thickness: 0.014117993956454316
        pose: {x: -0.13811151129065713, y: -0.03828585187503894, yaw: 0.5127921194115816}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0723633249943801
        size_b: 0.04879843793516202
        thickness: 0.017846995961219136
        pose: {x: -0.03559580869878523, y: 0.028074976993434225, yaw: 0.38232729965106804}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09669638183716545
        size_b: 0.09761006501796524
        thickness: 0.01552909918402094
        pose: {x: 0.008407384936709672, y: -0.04437310375849232, yaw: -1.119351557609137}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07871923616790405
        size_b: 0.07525694388600357
        thickness: 0.01466568723434241
        pose: {x: 0.07571705093382355, y: -0.06669825566766784, yaw: 2.205936502121328}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04170096044722534
        size_b: 0.04550803023451144
        thickness: 0.017565558314133076
        pose: {x: -0.06690122028782158, y: -0.041559654577381325, yaw: 2.390788257046152}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05717406552719756
        size_b: 0.04680542229497148
        thickness: 0.019301864079778505
        pose: {x: 0.14338476865943936, y: 0.009540798740634265, yaw: -0.1347650399363074}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06653129872887274
        size_b: 0.04713640924017322
        thickness: 0.012356220406082433
        pose: {x: 0.00010840236831780037, y: -0.1085996895300244, yaw: 0.15245596539357775}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05310797273675035
        size_b: 0.09490858088604393
        thickness: 0.011130944326616135
        pose: {x: -0.13254965818789097, y: -0.055204725494753706, yaw: -0.8398354368490333}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07133416935143713
        size_b: 0.05293675946930383
        thickness: 0.017206711964013112
        pose: {x: 0.10202996661139827, y: -0.1011228052570331, yaw: 2.5532454738323214}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06685403794761918
        size_b: 0.08282979295991154
        thickness: 0.01692504525892001
        pose: {x: 0.023005951427772203, y: -0.03599426524476754, yaw: 0.5201596941924764}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09158922011529307
        size_b: 0.07776896733155843
        thickness: 0.012807799585762279
        pose: {x: -0.10941255702216704, y: 0.050182884850008186, yaw: -2.0408933308355235}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08243875646360596
        size_b: 0.0925584401082854
        thickness: 0.017375445966132427
        pose: {x: 0.03885533534041111, y: 0.08218919400987346, yaw: 0.8217104324217761}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09910483621582425
        size_b: 0.05186770928342413
        thickness: 0.012709596412371111
        pose: {x: -0.11556190638080445, y: -0.025202750245952366, yaw: -0.3896344789552524}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06631390048097724
        size_b: 0.05203861044697144
        thickness: 0.011983031642999853
        pose: {x: 0.009113359109395064, y: -0.07945102250912196, yaw: 0.22875274013614266}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06623893959892903
        size_b: 0.07194851437323375
        thickness: 0.015680282240343478
        pose: {x: -0.11038636200055464, y: 0.06808084903873066, yaw: 0.26914423086496875}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04118632160302591
        size_b: 0.05958744839868372
        thickness: 0.017777422224259553
        pose: {x: 0.09225752826719993, y: -0.007396843632651695, yaw: -2.995786192444814}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07441481953343931
        size_b: 0.06355215816366397
        thickness: 0.013933387756401381
        pose: {x: -0.024024689338952826, y: 0.025739783050437587, yaw: 0.36870309435264037}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04351464482394408
        size_b: 0.08833415590664029
        thickness: 0.01156940788692483
        pose: {x: 0.04089644332032047, y: -0.10746855141164043, yaw: -0.12808657284628788}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07928855575533056
        size_b: 0.07928671553750426
        thickness: 0.019028698849648293
        pose: {x: -0.13415838949478115, y: -0.04467940355240503, yaw: -1.543602539970689}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04452450736277552
        size_b: 0.09597510827395497
        thickness: 0.015218710000708287
        pose: {x: 0.11723085743461023, y: 0.006083128111479957, yaw: -1.2528396805961612}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06239068442011268
        size_b: 0.09825002472844682
        thickness: 0.019112319478231245
        pose: {x: 0.1299626283423115, y: 0.08001829789185441, yaw: -0.48178566670158984}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04155018033146954
        size_b: 0.09523624920567514
        thickness: 0.013400743798397455
        pose: {x: -0.11306574587805088, y: 0.023067285022649348, yaw: -1.519461177935891}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06203348673191676
        size_b: 0.05564408163511513
        thickness: 0.01045510455543062
        pose: {x: 0.029796553713908602, y: -0.00938652449018243, yaw: -0.6078429096849693}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06474921233304248
        size_b: 0.08795927220996194
        thickness: 0.010919067986262236
        pose: {x: -0.08016653054160454, y: -0.10181407730888346, yaw: 2.758349353098816}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06803592795942155
        size_b: 0.06600797941852578
        thickness: 0.018161427029066993
        pose: {x: -0.020021083151505192, y: -0.01265365489990658, yaw: 2.277822790347064}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06737960733375684
        size_b: 0.09277973328896053
        thickness: 0.01685407490280643
        pose: {x: -0.11513913304359721, y: -0.012631900851606398, yaw: -1.1781038625230245}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06712176157617787
        size_b: 0.090107856518058
        thickness: 0.013415896685491417
        pose: {x: 0.12378832091985711, y: -0.05243283929784763, yaw: -2.475366269656888}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0690517215573876
        size_b: 0.06592798285260253
        thickness: 0.010215158087127092
        pose: {x: 0.06457086153294034, y: 0.08436262256820068, yaw: 2.396960833415937}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05450262785171021
        size_b: 0.0547591431265097
        thickness: 0.011896846495855406
        pose: {x: 0.041763071999721124, y: -0.10458891948114915, yaw: 0.7677024498026861}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05682579803354242
        size_b: 0.05989142257741765
        thickness: 0.018338624535182292
        pose: {x: -0.14683171034287767, y: 0.08323597137939195, yaw: 2.748839855626106}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0422209894948432
        size_b: 0.07640841780422686
        thickness: 0.011547025469159169
        pose: {x: -0.018311205348510162, y: 0.06302579291329943, yaw: -0.13649286576848274}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05121686998878077
        size_b: 0.04983922583771362
        thickness: 0.010653549489620736
        pose: {x: -0.03266667882954502, y: -0.07657133382877647, yaw: -2.876529472380794}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08749000434484272
        size_b: 0.08987613314981133
        thickness: 0.017073874718380632
        pose: {x: 0.08905326770767161, y: -0.03012946129819019, yaw: -0.7862310167039905}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06753969429405265
        size_b: 0.0998723587770321
        thickness: 0.018095964223965852
        pose: {x: 0.12006447118278044, y: 0.09283752298320833, yaw: -2.156533054489869}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09435335342830087
        size_b: 0.08875468897415709
        thickness: 0.017713605629326043
        pose: {x: -0.12495445573926672, y: -0.031612486283176866, yaw: -1.2639787159550466}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.051957699410082464
        size_b: 0.04159770395106239
        thickness: 0.014151036874846028
        pose: {x: -0.10972789404772933, y: 0.07090586265536408, yaw: -2.5849321360086015}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.049148657384217476
        size_b: 0.04581134614654418
        thickness: 0.014475643997517816
        pose: {x: 0.12398727541562984, y: 0.09397507093635357, yaw: 3.103419012418705}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08653652610575559
        size_b: 0.07940407947635353
        thickness: 0.015077939670506304
        pose: {x: -0.011042130614125317, y: 0.06299647654903837, yaw: 2.14492097633073}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0613281376047428
        size_b: 0.044112672505865806
        thickness: 0.01628232802471549
        pose: {x: -0.13702019635837434, y: -0.02717643601515235, yaw: 1.2015074904588863}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.058135776655227046
        size_b: 0.09932308143452506
        thickness: 0.015573880763795497
        pose: {x: 0.1228628249546028, y: -0.08874114796861356, yaw: 2.035581342531409}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04514114786024376
        size_b: 0.06458391835243224
        thickness: 0.015685636105696486
        pose: {x: 0.03588685636327643, y: 0.02470160262939211, yaw: -2.5130017303249934}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.058171166753025395
        size_b: 0.054322187497616234
        thickness: 0.014577270154030687
        pose: {x: 0.0919456966797603, y: 0.09362177907049923, yaw: 0.17419296285354724}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05233128999683536
        size_b: 0.06416805615152016
        thickness: 0.01121836878661572
        pose: {x: -0.0756061400888968, y: -0.10124239574346625, yaw: -2.0018738259713347}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08965810385606529
        size_b: 0.05848055981635582
        thickness: 0.015612923209781766
        pose: {x: 0.007260287358146683, y: 0.04116678104837462, yaw: 0.34390997502206977}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06159844566416307
        size_b: 0.049065922833143275
        thickness: 0.017899634611641308
        pose: {x: 0.11640218781528258, y: -0.07048953996525056, yaw: -0.05208918960130493}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04585254133695356
        size_b: 0.0902923128229886
        thickness: 0.01850643965072934
        pose: {x: -0.11884652892135737, y: 0.05311078624204543, yaw: -1.7574012213561792}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07576327478482735
        size_b: 0.05488815682375032
        thickness: 0.013136195314370781
        pose: {x: 0.14635014833132434, y: 0.03569007566101656, yaw: -2.760658741273987}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05624378789729975
        size_b: 0.09418706586380948
        thickness: 0.019696084007357277
        pose: {x: 0.01756898819783953, y: -0.032177632031757136, yaw: 1.880831652681593}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.046188750181581854
        size_b: 0.07304923796656826
        thickness: 0.015698898879548707
        pose: {x: 0.14911103213778085, y: 0.044574062548335985, yaw: -1.0422913734583656}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04169095026962552
        size_b: 0.041940974488800485
        thickness: 0.014109724433761984
        pose: {x: -0.08449373779809352, y: 0.11233407848728139, yaw: -1.9345506067763665}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06982054804408977
        size_b: 0.07088220525674553
        thickness: 0.01709145858446417
        pose: {x: 0.08486481145369881, y: -0.0545661704004818, yaw: -1.4178912665526489}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04684568502018665
        size_b: 0.07335513912654593
        thickness: 0.017613756780110467
        pose: {x: 0.050456020104522825, y: 0.10335330650440755, yaw: 0.052305660676710275}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08586981946597183
        size_b: 0.05780809922389624
        thickness: 0.014026361445590819
        pose: {x: -0.10896007287094173, y: -0.006072406558347537, yaw: -0.8728503183840317}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08444308652219389
        size_b: 0.06523092940562694
        thickness: 0.013542308562289086
        pose: {x: -0.06353777911115985, y: -0.014591764435254367, yaw: -0.9473788996136729}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.044661840192480526
        size_b: 0.08013810932091836
        thickness: 0.014826545781620206
        pose: {x: 0.03506225063310631, y: 0.07281920771530123, yaw: 2.923643267278279}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07863794940837496
        size_b: 0.07494812430720432
        thickness: 0.019158036387675104
        pose: {x: -0.03465781206701002, y: 0.11100326676923639, yaw: 0.8910724037437703}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06073497355497626
        size_b: 0.07976320880106363
        thickness: 0.011242263897245376
        pose: {x: 0.12744303668822063, y: 0.036033399384996, yaw: 2.6433525120605808}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07393208156207545
        size_b: 0.07685781739983841
        thickness: 0.013034185983481841
        pose: {x: -0.10633192393857602, y: 0.06467267507347951, yaw: 2.345611452771208}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05384997744442562
        size_b: 0.09676654464853635
        thickness: 0.018918034407119644
        pose: {x: 0.09364063564660383, y: -0.0810735137560275, yaw: 3.130751138495512}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07112075585523503
        size_b: 0.07190669591735799
        thickness: 0.016098608214541784
        pose: {x: 0.06192265099809288, y: -0.06800278036628515, yaw: 0.032122650226138916}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07473821911880671
        size_b: 0.04144118041938554
        thickness: 0.013797003994622569
        pose: {x: 0.035489815845824196, y: 0.04963430337014543, yaw: 1.9363501557794551}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07521985611293479
        size_b: 0.04345005314289574
        thickness: 0.016466008009239898
        pose: {x: 0.13395416810497032, y: 0.06589738367727105, yaw: -1.37948850930484}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.049444560353292505
        size_b: 0.051289610746983044
        thickness: 0.019087471155709235
        pose: {x: -0.0603432572956836, y: -0.036706936701736165, yaw: -1.8978085986406097}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047628072934281146
        size_b: 0.060343485556563305
        thickness: 0.011599488658496845
        pose: {x: -0.04436207862122413, y: 0.10125997677537107, yaw: -1.1913273488355858}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044449309464328714
        size_b: 0.08464904240757078
        thickness: 0.012459343748346926
        pose: {x: 0.08747481126123122, y: 0.11280704519842205, yaw: 0.9224378473259627}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04078320090306121
        size_b: 0.042161878638284134
        thickness: 0.01883769930162086
        pose: {x: -0.1302860362641237, y: -0.0517131623836348, yaw: -1.0550165521394335}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07091024674209301
        size_b: 0.09560687202586073
        thickness: 0.011022360402126053
        pose: {x: -0.09367206727010993, y: 0.03923359432882037, yaw: -1.9006352570350107}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04266542647441549
        size_b: 0.047764599172421554
        thickness: 0.017114919344845547
        pose: {x: -0.11146212784744332, y: -0.11635416218457059, yaw: 0.39721405814672295}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06596008921074234
        size_b: 0.07315806919288001
        thickness: 0.011846494185986503
        pose: {x: 0.13434547786905107, y: -0.08462569856750127, yaw: -0.3771505671734041}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04487615866370234
        size_b: 0.07741932081619815
        thickness: 0.016436797535458424
        pose: {x: 0.030488864793391912, y: 0.019437417555237035, yaw: 2.4578018969254467}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07280427355978539
        size_b: 0.08388374554195083
        thickness: 0.014227306946873198
        pose: {x: 0.012866161615519012, y: -0.04728868808307185, yaw: 0.6133635337110106}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.041160492292645755
        size_b: 0.09803186436756839
        thickness: 0.014609906640843355
        pose: {x: 0.14766988976767884, y: -0.02668181560963058, yaw: -2.245981331492611}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0794751396119892
        size_b: 0.048977818009358395
        thickness: 0.01861545581652801
        pose: {x: -0.06760145486731364, y: 0.05695283435295764, yaw: 1.4980473324069692}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06325505461687805
        size_b: 0.07654732867482214
        thickness: 0.010172386872456276
        pose: {x: 0.08455495966498724, y: -0.10203734250257371, yaw: -1.74403109883147}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07562548680582
        size_b: 0.05547651047185953
        thickness: 0.013487745468192397
        pose: {x: 0.012859648317184363, y: 0.07384663814916312, yaw: -1.918446374100753}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0760262406251547
        size_b: 0.09003903449978025
        thickness: 0.011947021155390107
        pose: {x: 0.031565584421331644, y: -0.03253994230968352, yaw: -2.427672431935321}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07013125474178128
        size_b: 0.09724213463783615
        thickness: 0.010101231450245359
        pose: {x: -0.10702234514795755, y: -0.022586381171428804, yaw: -0.4394142455458714}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.058845282702971374
        size_b: 0.07954104215013053
        thickness: 0.018907231427364043
        pose: {x: -0.13685091518597564, y: 0.0568390044995902, yaw: -0.7444399658302521}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0751218036254051
        size_b: 0.050716540878049776
        thickness: 0.01026618043809532
        pose: {x: -0.04397454616702809, y: -0.08963444847344688, yaw: -0.9868820593003935}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09803020631413298
        size_b: 0.044504996664826706
        thickness: 0.01976909916596959
        pose: {x: 0.11759158469766104, y: -0.0920337376631562, yaw: 3.041952470129461}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.044049118756927505
        size_b: 0.07586385505051571
        thickness: 0.010169751420572833
        pose: {x: -0.0743086973143589, y: 0.059895404155243775, yaw: -0.8909286257149454}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08522119016345199
        size_b: 0.04035429254481981
        thickness: 0.011875209722602162
        pose: {x: 0.08965336065644611, y: 0.09888322522316806, yaw: -0.002649257165630914}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07075374497309543
        size_b: 0.07032807030875586
        thickness: 0.013339174456412323
        pose: {x: -0.057494663269157795, y: -0.011945380326330801, yaw: 1.848559869761857}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05375693512775671
        size_b: 0.0855853046765397
        thickness: 0.01554602369631036
        pose: {x: 0.042708970573487076, y: 0.058573452883572075, yaw: 1.5166638952908817}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07614399561340965
        size_b: 0.04263938361379376
        thickness: 0.012624463243904087
        pose: {x: -0.10152206498793623, y: -0.09755348984872036, yaw: 2.173858656316476}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06774523503381524
        size_b: 0.08983745219181001
        thickness: 0.019648553542475966
        pose: {x: -0.12837004068266555, y: 0.07502769451084534, yaw: 0.08368013611830882}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0760258973997287
        size_b: 0.046592866409122934
        thickness: 0.016808633624315672
        pose: {x: -0.13690982363984022, y: 0.017620041952608023, yaw: -0.7033206870304904}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0953419298774058
        size_b: 0.04913103407442434
        thickness: 0.013694037658827573
        pose: {x: 0.12043682332851643, y: -0.027279083620178793, yaw: 1.5346978814135088}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08048095098630272
        size_b: 0.06332079493330421
        thickness: 0.015413066590906455
        pose: {x: -0.030380604968623187, y: -0.048076510695990574, yaw: -1.999301217544173}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05519925038826284
        size_b: 0.09927087122840167
        thickness: 0.015612744821405369
        pose: {x: -0.029695243010353423, y: 0.09219587486730976, yaw: -2.3294071077811496}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09059556207494826
        size_b: 0.08277991385735144
        thickness: 0.012567516935760258
        pose: {x: 0.06548267082629525, y: 0.07348654629631884, yaw: -1.8383010854423416}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05295812986566761
        size_b: 0.04385856350644953
        thickness: 0.01317177564897914
        pose: {x: -0.026665905033888188, y: -0.011487117498171301, yaw: -0.8378799900389349}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07898209740661129
        size_b: 0.05853039355794662
        thickness: 0.010196564900106469
        pose: {x: -0.09654611398563175, y: -0.033233042964625356, yaw: 2.767919940621945}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06498596754491542
        size_b: 0.09015863644038932
        thickness: 0.018808355877558684
        pose: {x: -0.1041438465933074, y: 0.0801378568825209, yaw: 2.004701137523134}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06410134362504605
        size_b: 0.06051940015340396
        thickness: 0.016803433552944325
        pose: {x: 0.08211204218753002, y: -0.06442798308888313, yaw: -0.6148215401632942}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06029833443210419
        size_b: 0.04762044843431718
        thickness: 0.018690822319329028
        pose: {x: 0.1265038700958334, y: -0.09309846635911573, yaw: 0.52314958427313}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046787967438545214
        size_b: 0.052581793027939076
        thickness: 0.0192107024271918
        pose: {x: -0.11259314568213379, y: -0.0595618516345051, yaw: -0.4283434528034169}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0984066315474629
        size_b: 0.07485264736643293
        thickness: 0.013914972693429242
        pose: {x: 0.0429934695828072, y: -0.08072900115601639, yaw: 2.3169733198421705}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04427091751604566
        size_b: 0.0874237624103294
        thickness: 0.012061335633094151
        pose: {x: 0.01004279042897463, y: 0.05365885253444019, yaw: 0.9733247842281054}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05955436688066423
        size_b: 0.09572727728334329
        thickness: 0.011070590678234921
        pose: {x: 0.0932501925151227, y: 0.08164600016722012, yaw: -1.2656082595017406}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09763665153176904
        size_b: 0.07571612664211436
        thickness: 0.015674102446390677
        pose: {x: -0.05906770320760142, y: 0.08684232266767813, yaw: -0.9079721300724808}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04418916903490309
        size_b: 0.04710226493021446
        thickness: 0.013931667637322776
        pose: {x: -0.007502797664349109, y: -0.047057222011958486, yaw: -2.0501169320022425}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05865712431628706
        size_b: 0.0734457997277966
        thickness: 0.013345671019735298
        pose: {x: -0.09748338079690588, y: 0.08386967057860961, yaw: 1.2711141852978836}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0677446614220179
        size_b: 0.09292000987678889
        thickness: 0.01776936195993122
        pose: {x: 0.11481956334771862, y: 0.08532446185096959, yaw: -2.792967723952109}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07486034596333206
        size_b: 0.06474386115421442
        thickness: 0.013737617707454797
        pose: {x: -0.0661096508541669, y: -0.014205305483964259, yaw: -0.8995720147700212}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09865507626590736
        size_b: 0.06408360373307434
        thickness: 0.011525728466394214
        pose: {x: 0.08118048111025408, y: -0.06324207416450112, yaw: -2.4388826835420665}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08647095013176395
        size_b: 0.05819942834065685
        thickness: 0.015616457573417043
        pose: {x: 0.0020488542489769113, y: 0.07911495846302294, yaw: -2.2178699037111373}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09218965309558208
        size_b: 0.045626605543720215
        thickness: 0.015599448255901472
        pose: {x: 0.12631391128032352, y: -0.08978448284317589, yaw: 1.5070718645367283}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.080595115051867
        size_b: 0.07130407362937384
        thickness: 0.019218354678533296
        pose: {x: 0.0595060999025043, y: 0.08544268976135028, yaw: 2.7426490603147897}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0857005716289451
        size_b: 0.06201146986313477
        thickness: 0.01538853408254858
        pose: {x: -0.08098952275446136, y: 0.08691059703305631, yaw: -2.84140057317318}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04816227015543459
        size_b: 0.09566727531025856
        thickness: 0.012786508921509938
        pose: {x: -0.0815802902309157, y: -0.09688850414444013, yaw: -0.2885401634580478}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05232791970309219
        size_b: 0.04495886417788969
        thickness: 0.0102934650503088
        pose: {x: 0.1184125438260267, y: 0.02668296823005542, yaw: 0.5285148840119036}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06046090214435795
        size_b: 0.08145841878460036
        thickness: 0.012387124002247882
        pose: {x: 0.030086548996488244, y: 0.013893636834141826, yaw: 1.0090446677791531}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09565641530011337
        size_b: 0.07877166602053554
        thickness: 0.017252028413851823
        pose: {x: 0.0385902301840578, y: -0.029403343499880844, yaw: -0.5532972000817531}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08194671161582193
        size_b: 0.08693274387802567
        thickness: 0.015479445667597775
        pose: {x: 0.13105452619607091, y: 0.05836174105851616, yaw: -0.6776500314122358}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06168992210039097
        size_b: 0.05633943791577427
        thickness: 0.012503535965970165
        pose: {x: 0.07252947100491289, y: 0.08451576504741082, yaw: -1.79951786128224}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07147567599551946
        size_b: 0.0731830230754936
        thickness: 0.016013610162935604
        pose: {x: -0.0014700666030103837, y: 0.03588238766657828, yaw: 2.2188213833159782}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07620126501257894
        size_b: 0.08536584124162531
        thickness: 0.010088903140073635
        pose: {x: -0.12424585125047985, y: -0.09688481125082024, yaw: 0.6098897769369223}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05073555557633576
        size_b: 0.06815035138179065
        thickness: 0.019656799592886746
        pose: {x: -0.13477272410954155, y: 0.041983133504757686, yaw: -1.8494312061682603}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05174504701913673
        size_b: 0.07796071653603508
        thickness: 0.010821638597085856
        pose: {x: 0.034477003129989275, y: -0.10777144801810001, yaw: 0.36120930644087057}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05874408304009539
        size_b: 0.06783645115116989
        thickness: 0.013729143833024138
        pose: {x: -0.048671611141313936, y: 0.013961363234821056, yaw: -2.0842397869598353}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06491172706081258
        size_b: 0.0715806819061402
        thickness: 0.014299241974434364
        pose: {x: -0.13768035611749685, y: 0.1043596740179008, yaw: -1.5989372620733995}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04533976850461431
        size_b: 0.06949452704222647
        thickness: 0.01640875152183724
        pose: {x: -0.09847035771289613, y: -0.08589368893307436, yaw: 1.6471295658406007}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07613410329379261
        size_b: 0.06807714641262631
        thickness: 0.016098822883455127
        pose: {x: -0.13505874096545842, y: 0.010262992873472876, yaw: 2.0461007655936143}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05556200046608868
        size_b: 0.08129973130523846
        thickness: 0.010549679359882488
        pose: {x: 0.07479066800655557, y: 0.04410301377855519, yaw: 2.8695904660392078}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06898748284022752
        size_b: 0.06166349982523339
        thickness: 0.019832669778401504
        pose: {x: -0.05808343036065346, y: 0.08143334069729069, yaw: 0.8875858010829916}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06411198259198679
        size_b: 0.04803521356975031
        thickness: 0.013518460300492266
        pose: {x: 0.10440964596100424, y: -0.03228499009512423, yaw: 2.090407681993173}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05388362137043026
        size_b: 0.06036597451436942
        thickness: 0.010176151249419034
        pose: {x: -0.11418246111089815, y: -0.017238498281895206, yaw: 1.2843004711949861}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05562576944310588
        size_b: 0.05770219049988397
        thickness: 0.01912528656355874
        pose: {x: 0.017143399005394216, y: 0.10398804787890567, yaw: -0.2862366257251634}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08048589456498544
        size_b: 0.04011189506804501
        thickness: 0.01015098278046745
        pose: {x: -0.017607112559037852, y: 0.0018200186507782157, yaw: 0.9330239674959762}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0723968677266491
        size_b: 0.0696469522266832
        thickness: 0.014848830653267319
        pose: {x: 0.13276053241506822, y: 0.09765128414935023, yaw: 1.4521352605942397}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.046182243984376245
        size_b: 0.0865045211829415
        thickness: 0.018597368669971547
        pose: {x: 0.10424416678763868, y: 0.07181341367039332, yaw: -0.8733244534383684}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07445247830528481
        size_b: 0.04530155529593787
        thickness: 0.01562019794424949
        pose: {x: -0.08474015126555201, y: 0.08076388382525893, yaw: -2.9830950142693635}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09724027049347081
        size_b: 0.09160537159531787
        thickness: 0.015098281010059899
        pose: {x: -0.03666467036302404, y: -0.018116092658606656, yaw: 1.3398714020190319}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06956047380330618
        size_b: 0.04347508357801705
        thickness: 0.011426351316370627
        pose: {x: 0.09750034453058506, y: -0.029997187345335727, yaw: 0.19716986024618643}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08020492504958282
        size_b: 0.07340876597762473
        thickness: 0.01915988797961975
        pose: {x: -0.004195210369308755, y: 0.09739620379236555, yaw: -0.010947481855153818}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0678269515243847
        size_b: 0.07183938441325745
        thickness: 0.014103458359586825
        pose: {x: 0.009363057537513292, y: -0.1004335367068538, yaw: 0.8080784050360212}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09998829432962147
        size_b: 0.06117457242030827
        thickness: 0.01934702534627777
        pose: {x: 0.06561088356011877, y: 0.07391402075857387, yaw: -1.4879081088925437}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08016496386600926
        size_b: 0.09879706730207702
        thickness: 0.01752445184367152
        pose: {x: -0.14577250468745018, y: -0.07621589894566776, yaw: 2.793125760698895}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09640964331098432
        size_b: 0.07832998682211892
        thickness: 0.018541421812998428
        pose: {x: -0.038360679984058205, y: 0.0049462065458802384, yaw: -0.052806591473975484}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0665059828570608
        size_b: 0.07399298016464491
        thickness: 0.017595153467497533
        pose: {x: 0.13005568097573342, y: -0.0017037342302242964, yaw: -1.9346847194787076}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.057820625681832875
        size_b: 0.04153253781372227
        thickness: 0.014347095325325614
        pose: {x: 0.027965116586745886, y: -0.0536088877667399, yaw: -1.1564231404417749}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06149326309373723
        size_b: 0.0637835191033606
        thickness: 0.01941482507869582
        pose: {x: -0.1254401015070482, y: -0.015286814933121382, yaw: -2.7724051845912423}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09359822684854205
        size_b: 0.04406126957956888
        thickness: 0.018186450910080205
        pose: {x: 0.03878413249124399, y: 0.053867029126224986, yaw: 1.0842870237160218}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.055280636532282795
        size_b: 0.04041443141860442
        thickness: 0.011885320927068482
        pose: {x: -0.012532879237260514, y: -0.05440951562347038, yaw: 3.141282532585973}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07822712703694615
        size_b: 0.0628431655095952
        thickness: 0.012182209581243969
        pose: {x: -0.06853652148266409, y: -0.09055951299302362, yaw: 0.2562564531985898}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06433995779230879
        size_b: 0.0979692893860426
        thickness: 0.01146028525009037
        pose: {x: -0.0365511471702574, y: 0.09272470543759906, yaw: -1.330750691093809}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07572808095726043
        size_b: 0.08497115410672426
        thickness: 0.015770138797085543
        pose: {x: -0.048468883201100044, y: 0.02482038054703911, yaw: -1.340116081413518}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057210114620600105
        size_b: 0.0659603266485672
        thickness: 0.012040364078308155
        pose: {x: 0.07029938161578983, y: -0.0015645853851932179, yaw: 0.16299198456538866}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06225172738603797
        size_b: 0.052328894306831665
        thickness: 0.018300951861745282
        pose: {x: -0.02356782876793645, y: 0.08802482311412294, yaw: -2.861595533843467}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05132727038822778
        size_b: 0.07043096976756073
        thickness: 0.010964382308010685
        pose: {x: -0.04557502504716604, y: -0.03446396826104091, yaw: 1.7871724998056493}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0731551709336241
        size_b: 0.0664854707812107
        thickness: 0.01577005510495805
        pose: {x: 0.03463710002793441, y: -0.05656880971164997, yaw: -2.549366603460977}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.043333807993119255
        size_b: 0.05301103965915269
        thickness: 0.011627594622373696
        pose: {x: -0.07722687848408877, y: -0.004345812443720204, yaw: 2.729735413499312}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.060900607517701294
        size_b: 0.09502392249453774
        thickness: 0.014740278904322363
        pose: {x: 0.05515491094275218, y: 0.01829233022908419, yaw: -3.0643367622479336}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.041919231080646484
        size_b: 0.04702490103197804
        thickness: 0.013015626959673324
        pose: {x: 0.11525895173159675, y: 0.04508753255401715, yaw: 2.943420517447322}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07865265677676231
        size_b: 0.049383245857142724
        thickness: 0.011718457755123852
        pose: {x: -0.045562274724590845, y: -0.0719975451404916, yaw: 1.661639640786989}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05712364206093381
        size_b: 0.09707078770566838
        thickness: 0.014230643786397518
        pose: {x: 0.026067548474005886, y: 0.08609792000326008, yaw: 2.454884105056572}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09637014718916592
        size_b: 0.04299797840772676
        thickness: 0.011507308316175135
        pose: {x: -0.12008893726852692, y: 0.06642278768931503, yaw: 0.7227237732310958}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.045125753034949194
        size_b: 0.07931604921475748
        thickness: 0.01171992181750088
        pose: {x: 0.11448762784237351, y: 0.028103363461059544, yaw: -3.081624227120132}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06878819982481878
        size_b: 0.05556867471603437
        thickness: 0.015170136885233398
        pose: {x: 0.06373190228899242, y: -0.027385295420462807, yaw: -0.22787607951884636}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051859366376183
        size_b: 0.07815135322118483
        thickness: 0.014851162846885112
        pose: {x: 0.13713861504265842, y: -0.08201026850798067, yaw: -0.6571300211187867}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04861143091810432
        size_b: 0.07655692712849894
        thickness: 0.017854617114796786
        pose: {x: -0.09999139407815395, y: -0.09956054789004468, yaw: -0.8948041955428656}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09617147997742034
        size_b: 0.0577310553376311
        thickness: 0.0119906329711295
        pose: {x: 0.02890070571230749, y: 0.004298242797236812, yaw: -1.7342594243969083}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07885685729750913
        size_b: 0.09234335215276346
        thickness: 0.01424471964978748
        pose: {x: -0.13835911862776434, y: 0.07763989779471747, yaw: 0.3795726831638655}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06362966035165844
        size_b: 0.0918104881328258
        thickness: 0.017090069576195653
        pose: {x: 0.09488934353331815, y: -0.07285717788562533, yaw: -1.2312661956722977}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09357788529824496
        size_b: 0.05815517568109502
        thickness: 0.014443383834506988
        pose: {x: 0.04057376463684803, y: 0.06914935973550271, yaw: -2.296875046378248}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060322836174020546
        size_b: 0.0904487990452443
        thickness: 0.014733984792102021
        pose: {x: -0.08839500712060691, y: 0.0028069791781320796, yaw: -2.3083036621149295}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05740979013278398
        size_b: 0.0700300647438069
        thickness: 0.016703486072129875
        pose: {x: -0.09836624466465105, y: 0.08345435120085826, yaw: 2.628079927991971}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06021635938532349
        size_b: 0.09979032209710462
        thickness: 0.01876763016074431
        pose: {x: 0.09749428237339716, y: -0.0832828157536145, yaw: 2.681763279882121}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09424448895572557
        size_b: 0.08143414042905131
        thickness: 0.0197078043922382
        pose: {x: -0.019396064313320638, y: 0.04338688416438444, yaw: -0.4912618153385724}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0672934439746696
        size_b: 0.08040954516263685
        thickness: 0.011333115592020609
        pose: {x: -0.09104685006019614, y: -0.04106764016361811, yaw: -0.9398897071474535}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.045007967952257665
        size_b: 0.04075301149282577
        thickness: 0.01924310911136827
        pose: {x: -0.13308866223752439, y: -0.09160546986719072, yaw: 0.12142359585813223}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06845494834558016
        size_b: 0.04373855097797822
        thickness: 0.013501969576303568
        pose: {x: 0.12489180098801858, y: 0.09713604327396491, yaw: 1.540007256382765}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07564751056835792
        size_b: 0.08784685800231946
        thickness: 0.01581556786996355
        pose: {x: -0.035227603443119204, y: 0.02684236955693936, yaw: 2.698667719859385}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09595797721301443
        size_b: 0.0812345739508897
        thickness: 0.016102175241113806
        pose: {x: -0.11977141448345549, y: -0.08611770092358649, yaw: 1.9698673504163793}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0517691132766659
        size_b: 0.08985826745741929
        thickness: 0.018530013308170085
        pose: {x: 0.03906148674087376, y: -0.07691329791729117, yaw: 0.7647047998251484}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06037909784346781
        size_b: 0.056050576447243206
        thickness: 0.01314914976983424
        pose: {x: -0.06531794604692609, y: 0.10664259965657116, yaw: -1.3726019512843115}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06828982363029244
        size_b: 0.06629827018168202
        thickness: 0.0199972340285922
        pose: {x: -0.137314613215072, y: -0.003135454963211104, yaw: 0.2540966070030559}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.046672594552617776
        size_b: 0.09378841125774254
        thickness: 0.016495120519100088
        pose: {x: 0.09306696212691387, y: 0.0642742993159523, yaw: -0.9440858948541715}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0778472745803111
        size_b: 0.09353260175386766
        thickness: 0.01667642097636482
        pose: {x: 0.015898295277830377, y: -0.06693246691348397, yaw: 2.493734334682104}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04523690613632837
        size_b: 0.04607208207636389
        thickness: 0.013130609828800203
        pose: {x: 0.03786204753401537, y: 0.10211385739759973, yaw: -1.4730356745683346}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.055293593969678895
        size_b: 0.0669374301432131
        thickness: 0.014524469481371018
        pose: {x: -0.12537389758514278, y: -0.02280006727314017, yaw: -0.6204675135234563}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045148530431955484
        size_b: 0.06356723347608634
        thickness: 0.01488469587288083
        pose: {x: -0.0511857564360341, y: -0.1045923955266182, yaw: -1.6653963194564045}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0672000675277797
        size_b: 0.07867090715338915
        thickness: 0.01665148436438916
        pose: {x: -0.04375954641590887, y: 0.07945761736415516, yaw: -2.7849535520525786}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09262523643523046
        size_b: 0.062330298452396946
        thickness: 0.013318791420204864
        pose: {x: 0.11602027513717092, y: 0.03023171097714547, yaw: 2.021491851344309}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09228114385824951
        size_b: 0.09692887423126798
        thickness: 0.010614120336386349
        pose: {x: -0.041562268150635795, y: 0.08742828892269186, yaw: -2.0835160404596573}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07590892392338969
        size_b: 0.07853241623996246
        thickness: 0.013459815873078379
        pose: {x: -0.062284108821466844, y: -0.08555200500646737, yaw: -1.1053482926382974}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06949696337032557
        size_b: 0.056357599017551635
        thickness: 0.01540355641315726
        pose: {x: 0.06746562948705614, y: -0.010406257040664668, yaw: 2.591739038051572}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06723091697962946
        size_b: 0.04728174511628594
        thickness: 0.01153421508615925
        pose: {x: -0.1413640885270454, y: 0.005406108348743888, yaw: -0.20233350848016896}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07406984910455477
        size_b: 0.04899881464208877
        thickness: 0.01969964498490076
        pose: {x: 0.08155994915918449, y: 0.0833085066046716, yaw: 1.84170724273325}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04328089171838009
        size_b: 0.09145367421365971
        thickness: 0.010322811285534016
        pose: {x: 0.005555735984486748, y: -0.04787740207356836, yaw: 0.95613033347336}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05541689163956392
        size_b: 0.09653606683052271
        thickness: 0.01830930949412872
        pose: {x: 0.10693523652897216, y: -0.038263659382409596, yaw: -1.9846973815458495}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06293483269167108
        size_b: 0.0626855802804306
        thickness: 0.01019597784516499
        pose: {x: 0.055158108047488164, y: -0.004679088977028456, yaw: 2.8632959774624736}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044491913336517315
        size_b: 0.09259049860299894
        thickness: 0.015513992663008517
        pose: {x: -0.05273990274597268, y: -0.08223728292208765, yaw: 0.9423248393569468}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08423585030408333
        size_b: 0.05306929026991236
        thickness: 0.016272633698842836
        pose: {x: 0.02408367056760735, y: 0.08804746611138026, yaw: 2.875924033630435}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04790730719430058
        size_b: 0.06972428007596096
        thickness: 0.017038036359310046
        pose: {x: 0.14281044408801816, y: -0.08839056287621602, yaw: -0.12287721657354966}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05663709171509401
        size_b: 0.05089942716221949
        thickness: 0.018626883347944406
        pose: {x: -0.08798217945205111, y: -0.023570993269324284, yaw: 1.0163871182166284}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06108542151868327
        size_b: 0.054990518154579025
        thickness: 0.011309258220660543
        pose: {x: -0.026606382298335313, y: 0.03129961550263893, yaw: 2.645222521878095}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.051016498338242934
        size_b: 0.08933868979243424
        thickness: 0.011269710283463555
        pose: {x: -0.12794968362332784, y: 0.06795017675998866, yaw: 0.6072968324363806}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06657564780761036
        size_b: 0.08069138838784429
        thickness: 0.018051382054658578
        pose: {x: 0.12970141945356947, y: 0.09487730620491996, yaw: 1.2861888758677464}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06717100394328918
        size_b: 0.07589069794713063
        thickness: 0.019063220775897245
        pose: {x: -0.018899415564890776, y: -0.06446670815597168, yaw: -2.4265955462565074}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08805723990820502
        size_b: 0.09151142962405887
        thickness: 0.018750154610764225
        pose: {x: 0.03901971685866129, y: 0.015449743059783916, yaw: -0.08829370484688237}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07917629784027477
        size_b: 0.04352234316303381
        thickness: 0.014251278599485329
        pose: {x: -0.01228302716289148, y: 0.09832701796051191, yaw: 0.9512473183455015}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08825849464316021
        size_b: 0.08794293732383471
        thickness: 0.011032383015970685
        pose: {x: -0.052622371381336186, y: 0.08864293005357846, yaw: 1.066874800512914}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08550864023024074
        size_b: 0.06582012347292827
        thickness: 0.010274613359097368
        pose: {x: 0.11883814957265262, y: -0.03425585889435799, yaw: -2.6293221770450406}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.093260694642751
        size_b: 0.07146781739867497
        thickness: 0.015485495504051521
        pose: {x: 0.09852869087405744, y: 0.07190572776277573, yaw: 1.6217156005973923}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06584970478214418
        size_b: 0.09448197409116138
        thickness: 0.01805388610726934
        pose: {x: 0.032054652342608125, y: 0.023282797016211387, yaw: 0.7444104741215996}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.047145998016900406
        size_b: 0.07990858003745871
        thickness: 0.016282415275043174
        pose: {x: 0.009986448157651012, y: -0.0915970995043532, yaw: 2.6160744957089603}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06697713837636937
        size_b: 0.0695119934416819
        thickness: 0.01291643878728804
        pose: {x: -0.09977857253342623, y: -0.021617860584221077, yaw: -1.432277838639861}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08144395282857814
        size_b: 0.0545327531777374
        thickness: 0.012943540770077434
        pose: {x: 0.1270246651605065, y: 0.004179445052476111, yaw: 2.6336491737734375}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05973744862995573
        size_b: 0.06557310817209362
        thickness: 0.014095677145670928
        pose: {x: 0.13305160948647413, y: 0.08209696444764908, yaw: -1.8811336149577782}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04718300745370971
        size_b: 0.07264500066787283
        thickness: 0.010891830771234097
        pose: {x: 0.02891882437956786, y: 0.10258068532788495, yaw: 1.49106220362727}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09385058440246552
        size_b: 0.09774843182891038
        thickness: 0.01116928699582124
        pose: {x: -0.032612478368236636, y: 0.014065979770745113, yaw: -1.5156821316153948}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07115373747955726
        size_b: 0.05627252730048185
        thickness: 0.011939421583540048
        pose: {x: -0.11884435650653893, y: 0.08085216714382404, yaw: -0.21339968287969802}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0996075040263833
        size_b: 0.09580294620817617
        thickness: 0.01619062955254562
        pose: {x: -0.016611976120036398, y: -0.07648485542137835, yaw: 0.8070046320196376}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09589368401918612
        size_b: 0.04382964145975521
        thickness: 0.019424371747374214
        pose: {x: 0.03298840316343585, y: -0.03876599667045391, yaw: 2.029355584192155}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.052467867452452924
        size_b: 0.049404232235131074
        thickness: 0.013773434153509432
        pose: {x: -0.039445647012510604, y: -0.061254601934952, yaw: 1.1628718647033613}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09506479811243762
        size_b: 0.043340163736461206
        thickness: 0.01160331276854594
        pose: {x: 0.11715250148756615, y: 0.07414302958695701, yaw: -2.953736334038121}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07855739415007906
        size_b: 0.06670801795043974
        thickness: 0.018702921445757623
        pose: {x: -0.11686942785425172, y: 0.07022505629452833, yaw: -0.06363282440852913}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09370170273308867
        size_b: 0.0796720114511807
        thickness: 0.01602840204519438
        pose: {x: -0.025542610913505043, y: 0.07457450441719507, yaw: -0.37522923177835565}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04062192451688974
        size_b: 0.06367841298176949
        thickness: 0.01345561724181243
        pose: {x: 0.12024613359788269, y: -0.022461509906084934, yaw: 0.4630681705726376}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08555409144123416
        size_b: 0.047932984606837245
        thickness: 0.01678128532052063
        pose: {x: 0.010095292993129279, y: -0.07015645432805045, yaw: 1.5948323378460687}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08470283769133044
        size_b: 0.08372450708527486
        thickness: 0.011351645457136657
        pose: {x: 0.07337134561803535, y: 0.005094883457795185, yaw: 1.4207359456333428}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06868733975821228
        size_b: 0.07288175395741217
        thickness: 0.014864876571789126
        pose: {x: 0.021261628181050374, y: 0.08289846840609374, yaw: 2.602506424834151}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07023399932682109
        size_b: 0.07341539968716808
        thickness: 0.017744745770805006
        pose: {x: -0.03131368689016609, y: 0.0263612520710024, yaw: 0.7415768116037436}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.053617981603740136
        size_b: 0.04622335763006861
        thickness: 0.017538083635602657
        pose: {x: 0.09509782780562351, y: -0.06288020367326753, yaw: 0.4234753327344096}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08828626935572614
        size_b: 0.09538612929717907
        thickness: 0.01655913505302939
        pose: {x: -0.12200117420870585, y: 0.08449901589148859, yaw: 1.0164114953201278}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08187704744249971
        size_b: 0.09580393877111348
        thickness: 0.018379564142245723
        pose: {x: 0.03991640356990525, y: -0.02911134691230266, yaw: -2.450365381566036}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0712518362671633
        size_b: 0.061784319803831
        thickness: 0.01124164288887808
        pose: {x: 0.1500588396153937, y: 0.019852351453182704, yaw: -0.9702205683961362}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06364388168815555
        size_b: 0.05206787601383113
        thickness: 0.01807710624404623
        pose: {x: -0.05983960737766095, y: 0.05118092424317003, yaw: -1.1006276980325138}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06119034174671399
        size_b: 0.07709252495310263
        thickness: 0.013898003024186912
        pose: {x: -0.1002412499012602, y: -0.07235504946091813, yaw: -2.867434995169903}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06301430395007292
        size_b: 0.09856921721673867
        thickness: 0.016955176402384985
        pose: {x: 0.08927033937440779, y: 0.09453202676584557, yaw: -0.17943112111733495}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06475418140862137
        size_b: 0.08097994395270752
        thickness: 0.012038358529341299
        pose: {x: -0.1297633099060797, y: 0.0476064962326444, yaw: -2.1583669518890156}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.055719303539294864
        size_b: 0.06264881243545273
        thickness: 0.019887406207693824
        pose: {x: 0.15680582878814345, y: -0.0360338001874235, yaw: -2.6057549313173096}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06275260082946359
        size_b: 0.042714799463672994
        thickness: 0.010523770481622422
        pose: {x: 0.12755903435834018, y: 0.05143185532274022, yaw: 3.059101707177936}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050999199521437125
        size_b: 0.0883110890335965
        thickness: 0.018703053061117886
        pose: {x: -0.08557638795340376, y: -0.09808740588439416, yaw: -0.06168428331856157}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04723865555728356
        size_b: 0.06441413758474593
        thickness: 0.011566692533921086
        pose: {x: -0.02556683480187147, y: -0.0007269003093272053, yaw: -0.1853550695729127}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07137475914116731
        size_b: 0.08767540049400346
        thickness: 0.012117805893430223
        pose: {x: 0.07163988492615256, y: -0.005033046379150141, yaw: 2.121610897058596}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08661877369839374
        size_b: 0.04154857195213994
        thickness: 0.018615165217396847
        pose: {x: -0.022408389715616345, y: 0.08040646234188531, yaw: -1.8401652502654287}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0478692341612291
        size_b: 0.05689579597291792
        thickness: 0.011771470474285173
        pose: {x: -0.10294029471685522, y: -0.09618852445544249, yaw: 0.32388839731683383}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05713794848552704
        size_b: 0.07404440476695065
        thickness: 0.011333249549886829
        pose: {x: 0.14882538861097536, y: 0.05229170211507017, yaw: -2.790201921983993}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05425535812589858
        size_b: 0.0648228613122275
        thickness: 0.015381109082472274
        pose: {x: -0.04185502279569647, y: 0.062508036562477, yaw: 0.5351566307437778}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07108634778605134
        size_b: 0.07712105381261466
        thickness: 0.01147258446445758
        pose: {x: 0.10071634289755851, y: -0.05251565063690321, yaw: 0.8996581718215895}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09944370767227434
        size_b: 0.07737005351993499
        thickness: 0.017963738481633313
        pose: {x: 0.017463540788519555, y: -0.04781089324475646, yaw: 2.964561926347468}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08774834105143667
        size_b: 0.06337710374827452
        thickness: 0.01719668188177252
        pose: {x: -0.13037902829343523, y: 0.07909178569580128, yaw: -1.760309679948363}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.048036142782475366
        size_b: 0.07411246191910537
        thickness: 0.018749929283310866
        pose: {x: -0.06779778804395417, y: -0.03513646558139455, yaw: -0.713472052536301}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07215254223592105
        size_b: 0.07024968466186102
        thickness: 0.018646272920953604
        pose: {x: 0.10594567220824305, y: 0.076347654894725, yaw: -2.808166673074287}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05243042950208647
        size_b: 0.09146587527757308
        thickness: 0.015651819050990685
        pose: {x: -0.016663566324483847, y: -0.050888519180208605, yaw: 0.4130197458553786}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052304996047151664
        size_b: 0.06679139382599544
        thickness: 0.018427772540923808
        pose: {x: -0.12581092474861388, y: -0.010685725244349964, yaw: 1.5665203842336588}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.057855341602120705
        size_b: 0.09910061385818941
        thickness: 0.018913212579850763
        pose: {x: 0.029721200106769263, y: 0.012731153614888413, yaw: -2.194921727371698}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040054851001007905
        size_b: 0.051354144625132284
        thickness: 0.01778411071053185
        pose: {x: 0.028586027469458986, y: -0.10694423524873276, yaw: -0.23499785266569573}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07139311914430987
        size_b: 0.0478560406492097
        thickness: 0.014634852853072616
        pose: {x: 0.1216042292916241, y: -0.0044253701059495665, yaw: -2.5898646486121644}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.041960067304030964
        size_b: 0.051800951035605815
        thickness: 0.015889346436131234
        pose: {x: 0.049720740150391685, y: 0.1019326126799128, yaw: -0.5951702183563592}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09453913078979496
        size_b: 0.09092570958445399
        thickness: 0.013752084261255355
        pose: {x: -0.02454613530934943, y: 0.06776069673169774, yaw: 1.1965947236477792}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09695628116725695
        size_b: 0.08207182215117838
        thickness: 0.015518612523443283
        pose: {x: 0.03364208657860923, y: -0.07430848740572002, yaw: 0.21940336502068636}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06284632559445441
        size_b: 0.09890323186417183
        thickness: 0.01793567914968827
        pose: {x: -0.1308305614422674, y: -0.03299633707937763, yaw: 2.639241971063006}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06770837257856407
        size_b: 0.07604987921067105
        thickness: 0.018116818202487096
        pose: {x: -0.07709807046251536, y: -0.08097411001811103, yaw: -0.20738067449817743}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06605147890351867
        size_b: 0.040936052282682704
        thickness: 0.017400372020263486
        pose: {x: 0.0022490942935313174, y: -0.07785267363350465, yaw: 1.6737201686744445}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.058379295872317674
        size_b: 0.07873105223409683
        thickness: 0.015029194171814999
        pose: {x: 0.12788016353715273, y: -0.059544683014500416, yaw: 0.7264209571691271}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09724786883751638
        size_b: 0.08639065834963136
        thickness: 0.01916443091275361
        pose: {x: 0.024746608347018056, y: 0.07835375237953882, yaw: 2.1421946733240356}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04256439190385238
        size_b: 0.04429013461389786
        thickness: 0.013935095089444401
        pose: {x: -0.11312536682105948, y: -0.04336681155584282, yaw: 1.4085725008753478}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04074253690409929
        size_b: 0.05691903498850311
        thickness: 0.015030704340923306
        pose: {x: -0.05981024185696657, y: -0.08772750326773006, yaw: 0.063271626411054}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07803759140136554
        size_b: 0.09736178101092585
        thickness: 0.014425026480340834
        pose: {x: -0.07987568625420109, y: 0.017406454266761434, yaw: 1.475278150693871}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06368455352371657
        size_b: 0.07898890014027884
        thickness: 0.018181876516445882
        pose: {x: -0.04661900488517284, y: -0.07665593202016895, yaw: 0.7036986650386479}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08164236486079789
        size_b: 0.07615232112834208
        thickness: 0.012982913853692504
        pose: {x: -0.04319820546343742, y: 0.07942863777246559, yaw: 1.2046114999771955}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07969619439377007
        size_b: 0.06282045396943088
        thickness: 0.014916562662796671
        pose: {x: 0.07840928811579709, y: -0.0649425977066739, yaw: -2.9832618827529314}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08436826129612963
        size_b: 0.08109057124187799
        thickness: 0.010960622631795798
        pose: {x: 0.007181343778583732, y: -0.0037519853380434953, yaw: 1.106968649735597}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05770337806555449
        size_b: 0.07427407499359265
        thickness: 0.018854918418450314
        pose: {x: -0.10706159460379655, y: -0.07158357011216422, yaw: -3.0111644158525523}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.053357934364348644
        size_b: 0.049004447053222294
        thickness: 0.016444133372257988
        pose: {x: 0.13437638703292934, y: 0.05949995731664173, yaw: -1.4410707474744464}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.049352430684602155
        size_b: 0.043544134725079654
        thickness: 0.01951648004809413
        pose: {x: 0.023342067620117535, y: 0.05936302747487124, yaw: -2.725632086386116}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05441450185844436
        size_b: 0.06204774967226017
        thickness: 0.014515383501396086
        pose: {x: -0.049166795413339875, y: -0.04975388033231484, yaw: 0.8109543658071714}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.043471052574525375
        size_b: 0.06616767675092877
        thickness: 0.015423918089964366
        pose: {x: 0.15905632695911684, y: 0.0059699960403296615, yaw: 2.0330913622553295}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09165906256239567
        size_b: 0.0435036360101877
        thickness: 0.012422580923637157
        pose: {x: -0.11459198215128666, y: -0.06730931796286638, yaw: 1.2621115946104773}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07924219709569466
        size_b: 0.048933742768524184
        thickness: 0.016088171724598484
        pose: {x: -0.004109570005122798, y: -0.09556445776235031, yaw: 0.6174858175905551}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08640082604375188
        size_b: 0.06450349532564718
        thickness: 0.010206999095392907
        pose: {x: 0.07463363849968715, y: -0.01525203127755638, yaw: 1.829591821821035}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09258828516600719
        size_b: 0.04340562849565551
        thickness: 0.016081593410988103
        pose: {x: -0.0019088529579503744, y: -0.013924154188005022, yaw: -2.613795436398532}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07069562026941195
        size_b: 0.07815349054381844
        thickness: 0.015160793082129812
        pose: {x: 0.1327545463613932, y: 0.08307424196853044, yaw: -2.523119397118226}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04283852955320951
        size_b: 0.09526929905849235
        thickness: 0.01768295910902288
        pose: {x: 0.15141729959896047, y: -0.10406662453758672, yaw: 1.0644763669152555}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09208487986269825
        size_b: 0.09406288416369597
        thickness: 0.011423704720970207
        pose: {x: 0.12425679944897802, y: 0.0039530303513427845, yaw: 1.0804111914643686}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05253888450465231
        size_b: 0.07014097148055323
        thickness: 0.013970233504775387
        pose: {x: 0.024126137882495596, y: 0.08427305450362044, yaw: -2.045607069554949}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09130172152858698
        size_b: 0.06605230087537375
        thickness: 0.012218417150150117
        pose: {x: -0.08595681644525846, y: -0.09733690353962215, yaw: -2.936524406983974}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.042453842576192696
        size_b: 0.09060569289692189
        thickness: 0.013677447630579695
        pose: {x: -0.11469613791650918, y: -0.1106814645751005, yaw: -1.614093643505169}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07202015526358685
        size_b: 0.09546008584856724
        thickness: 0.016223748077541518
        pose: {x: -0.03420942020727388, y: 0.061841079835342816, yaw: 1.9403245826116473}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04039580332901011
        size_b: 0.043126452519870774
        thickness: 0.013462225429785493
        pose: {x: 0.06160528738482465, y: 0.07555148418307, yaw: -1.9528174527282651}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06912852214203123
        size_b: 0.042745378429125805
        thickness: 0.012969996403730689
        pose: {x: 0.14625281794451314, y: -0.0005527904300176023, yaw: 2.0360971552761553}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.043590170214088245
        size_b: 0.0895135146637557
        thickness: 0.01750823200471787
        pose: {x: -0.08750013128712551, y: -0.04641351858745224, yaw: 1.9545332982725192}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051139702019490064
        size_b: 0.07154356618863
        thickness: 0.010760603388303841
        pose: {x: 0.013917385079425942, y: -0.08341724098717218, yaw: -2.588109089973489}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05243753179798015
        size_b: 0.052357773908392274
        thickness: 0.014117932415028121
        pose: {x: 0.1323484791994596, y: -0.021232196919118734, yaw: 0.9983444273511086}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07769527071769344
        size_b: 0.0686752949253269
        thickness: 0.010918916786406536
        pose: {x: -0.03222628617271245, y: -0.06991573103358036, yaw: 0.49616829049003197}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053980639915430714
        size_b: 0.08819292536163396
        thickness: 0.012942278632362204
        pose: {x: 0.044412744948537114, y: -0.0836416005288266, yaw: -2.4183006759437387}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06922058319255103
        size_b: 0.09669818539178449
        thickness: 0.016809667502200268
        pose: {x: -0.13139738845924176, y: -0.036533633497310494, yaw: 1.026693026786953}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07149192123638254
        size_b: 0.04054333886216899
        thickness: 0.010972882796083022
        pose: {x: -0.046963778310960186, y: 0.03257571663040537, yaw: -1.8746494838672432}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06815094778124806
        size_b: 0.07520897304861371
        thickness: 0.016809649791563974
        pose: {x: 0.07398456648820298, y: 0.09143006800109957, yaw: 1.627605827197093}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04414614607605273
        size_b: 0.055722183831377496
        thickness: 0.015771482128925846
        pose: {x: -0.15548554921656205, y: 0.03363392202680565, yaw: -1.2963788160777414}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04566322768884606
        size_b: 0.09401701995269021
        thickness: 0.018177386485742925
        pose: {x: 0.013690344828681172, y: 0.023998287505675092, yaw: -0.5958770728568106}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0493725669471789
        size_b: 0.043217816615063666
        thickness: 0.01587118707996081
        pose: {x: 0.10160815653049202, y: 0.01214641911434533, yaw: 0.1701997631141503}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07594355740181874
        size_b: 0.055679835008267176
        thickness: 0.013702648856362484
        pose: {x: -0.02650199328891495, y: -0.05769857691801629, yaw: 2.3066769160791907}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09842810102333421
        size_b: 0.050940644838061946
        thickness: 0.0184674308275971
        pose: {x: 0.03649734912015348, y: -0.04120325774695832, yaw: 3.1004321521668805}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07057987907323846
        size_b: 0.09331828618608828
        thickness: 0.019183567461587732
        pose: {x: -0.13706262804306268, y: -0.029406953109778047, yaw: -1.7783916126671977}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.048962939020737756
        size_b: 0.09368436676084868
        thickness: 0.015802182537746057
        pose: {x: 0.15186807880364586, y: -0.10121138115425021, yaw: 0.26980968189252286}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05993525384682222
        size_b: 0.04153709627621588
        thickness: 0.010585390039810332
        pose: {x: 0.13122685458401726, y: 0.07029570860280557, yaw: 1.7227083971829806}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06376045576059201
        size_b: 0.09603140027376914
        thickness: 0.01646047197726252
        pose: {x: -0.08855718163351821, y: 0.06076971584014709, yaw: -0.24503708763917587}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04033866701172725
        size_b: 0.08227322597922876
        thickness: 0.015689802660028073
        pose: {x: 0.02871897493240913, y: -0.07825251616316901, yaw: 2.3753190246006417}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046061451424110535
        size_b: 0.08609662988021305
        thickness: 0.010620485709286006
        pose: {x: -0.021614117419350765, y: -0.10198087311195714, yaw: -0.6284013586064185}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04331805001052506
        size_b: 0.07780781166231333
        thickness: 0.015447421026621087
        pose: {x: 0.0010551604469491715, y: 0.054381756461274494, yaw: -2.78498557892644}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06652948485681287
        size_b: 0.05816213884339951
        thickness: 0.01669966194378751
        pose: {x: -0.14188373338259297, y: -0.04676423870716401, yaw: -1.830681698983042}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057141236225687855
        size_b: 0.08932011516561082
        thickness: 0.011654328195993588
        pose: {x: 0.06236740528426543, y: -0.07801486719201181, yaw: 1.0222647081765484}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.040850940634911646
        size_b: 0.09540527766436573
        thickness: 0.011046713149780823
        pose: {x: 0.010080962136777671, y: -0.026511691604440002, yaw: -0.8887072893631007}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05783769163921894
        size_b: 0.053355163801431085
        thickness: 0.017738277994974117
        pose: {x: 0.012620351582015715, y: -0.11147018714483878, yaw: 0.12909325687949025}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0680197069184414
        size_b: 0.05632236868456806
        thickness: 0.019642575929053066
        pose: {x: -0.031543518353347344, y: 0.05876811572294263, yaw: 0.2694461482526136}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07277566679771824
        size_b: 0.05423946524911888
        thickness: 0.018922082922496718
        pose: {x: 0.12501185620191704, y: -0.0348389404374545, yaw: 2.8689502704218484}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09099936930186453
        size_b: 0.09757167182519424
        thickness: 0.011830620174673378
        pose: {x: 0.09154548395377951, y: -0.011766602848948426, yaw: 2.349438580097029}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05468134650182242
        size_b: 0.04021325607712437
        thickness: 0.0158079099744246
        pose: {x: 0.05024050621900772, y: 0.07677340249640188, yaw: -2.44332032635075}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06122408934632491
        size_b: 0.0853877881263958
        thickness: 0.019238670285273977
        pose: {x: -0.01357529144130254, y: 0.050339926348042435, yaw: 1.9383490149036806}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07508659072667764
        size_b: 0.04437858348465187
        thickness: 0.015023107454670075
        pose: {x: -0.08150775378651909, y: -0.0754918790732878, yaw: 2.113478606109334}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06049382661286749
        size_b: 0.044302225435503766
        thickness: 0.012284863395433105
        pose: {x: -0.005539000624030455, y: -0.07332126807959183, yaw: 1.1075909411717824}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0675107206776547
        size_b: 0.0613754618156523
        thickness: 0.015139915710674193
        pose: {x: -0.04929521646361115, y: -0.008904181729759902, yaw: 1.1763765931231935}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08272833898975679
        size_b: 0.06029307981209772
        thickness: 0.01283276619762914
        pose: {x: 0.10382602435075591, y: 0.09225750122141871, yaw: 0.023977423811405885}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09812772659152148
        size_b: 0.08406827319675914
        thickness: 0.01242616433456551
        pose: {x: -0.04278586333366943, y: -0.048665325066322956, yaw: 1.3748642035429004}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09765568908227466
        size_b: 0.045829103110592295
        thickness: 0.01320709747192941
        pose: {x: -0.12271323490679503, y: 0.02479539966711075, yaw: 2.00947678335245}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05513341264164965
        size_b: 0.07252676038073802
        thickness: 0.016152780520896644
        pose: {x: 0.15043420955582895, y: -0.0135841469127361, yaw: -0.5623609916945065}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.059677952187645524
        size_b: 0.041958506943430195
        thickness: 0.011503612397940509
        pose: {x: 0.042706348474917805, y: -0.03809748687903708, yaw: -2.5775653265689744}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09019184822070392
        size_b: 0.0604505344659596
        thickness: 0.013123025709603123
        pose: {x: -0.02329542486458261, y: 0.06118445018633761, yaw: -2.3748339178955318}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08728400658706512
        size_b: 0.0998299935850886
        thickness: 0.01680839223420878
        pose: {x: -0.14237733948400352, y: -0.05949182215680701, yaw: 2.6613098167729454}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.055388645973442584
        size_b: 0.07270061438701049
        thickness: 0.013188394878887627
        pose: {x: 0.1412058490173845, y: 0.0700849442226992, yaw: 3.093471027593969}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.040259397007026604
        size_b: 0.06202847574555638
        thickness: 0.016445769526341605
        pose: {x: 0.005386502152916917, y: -0.017428475433813956, yaw: 0.3923620475052778}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05608515303696722
        size_b: 0.07287619992941069
        thickness: 0.016897073494628063
        pose: {x: 0.06307002980445675, y: -0.04839896397351419, yaw: 2.5904713930557364}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06214337508851169
        size_b: 0.07023973163059535
        thickness: 0.014261484015204811
        pose: {x: -0.02759658416407404, y: -0.10133862457553505, yaw: 2.2652933019764623}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08351337828731865
        size_b: 0.06693980443753933
        thickness: 0.015450664317988378
        pose: {x: -0.08398289136406603, y: 0.011404430363056245, yaw: -1.5945937050436596}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04312849753452691
        size_b: 0.06048213442634694
        thickness: 0.017188727539159565
        pose: {x: 0.00021918412894197936, y: 0.016275891812924492, yaw: -3.0871092783695713}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06279932118523401
        size_b: 0.04965702037340879
        thickness: 0.014524976612953013
        pose: {x: 0.14840484681108365, y: 0.037259349075922266, yaw: 1.9128973337855077}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04534514049962117
        size_b: 0.095146408394252
        thickness: 0.010228708704638287
        pose: {x: 0.07360528220240967, y: -0.07538464970451864, yaw: -2.2316750823199603}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06408649076117774
        size_b: 0.07248139483864616
        thickness: 0.010783137788965983
        pose: {x: -0.07782496015017262, y: -0.08985802151544663, yaw: -2.8870418854811772}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09987528545197147
        size_b: 0.055737237831469236
        thickness: 0.014012383104418236
        pose: {x: -0.12617291041844644, y: -0.028439589350555322, yaw: 0.3387166776286574}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04326431240097195
        size_b: 0.07133731650853314
        thickness: 0.01908500724570524
        pose: {x: -0.033437686852022974, y: 0.1077045929742195, yaw: 2.35751205139898}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04327366040998297
        size_b: 0.09428184969793549
        thickness: 0.01003641622628523
        pose: {x: 0.0010280523229739824, y: 0.041937607070634125, yaw: 1.9222574422907908}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08957255840359038
        size_b: 0.08762903329546452
        thickness: 0.015523720677820627
        pose: {x: -0.12523990451701933, y: 0.08456736463503808, yaw: 0.4893603816285603}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046470145315005804
        size_b: 0.09738453594443483
        thickness: 0.01367246350001276
        pose: {x: 0.07690871099106497, y: 0.0954383452555585, yaw: 2.7817447896820093}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0515362444945968
        size_b: 0.08409755830914065
        thickness: 0.013803587560156958
        pose: {x: 0.1382380491875239, y: 0.0867223210058331, yaw: 0.4270953410320817}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.042728588973927145
        size_b: 0.08038560024643406
        thickness: 0.0167258043721661
        pose: {x: 0.12852813338908922, y: -0.08694776468952384, yaw: -2.8104395287500807}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08668422227941967
        size_b: 0.08037172979847346
        thickness: 0.01998065403134417
        pose: {x: -0.007263472808912291, y: -0.0872281932185104, yaw: -2.6084732090318545}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09552410585964988
        size_b: 0.05843830313491216
        thickness: 0.01567539289269147
        pose: {x: 0.10773955655628906, y: 0.073288070217119, yaw: -1.5533404648608022}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.053861919927974775
        size_b: 0.04149119847050842
        thickness: 0.014450083208356328
        pose: {x: -0.04205714762598184, y: 0.09280148242247582, yaw: -0.6612580755574613}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.047284557859225
        size_b: 0.07943112390516313
        thickness: 0.011476403675061744
        pose: {x: -0.04852631669003152, y: -0.0709175834445578, yaw: 2.7373933649741167}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04606100885564296
        size_b: 0.07595155952717697
        thickness: 0.017482149508840632
        pose: {x: -0.07104674195668023, y: -0.008420434795148923, yaw: -1.3476369977543123}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0802691733735223
        size_b: 0.06041896687564138
        thickness: 0.016209345762450145
        pose: {x: 0.12241704592076644, y: -0.07813409433985946, yaw: 0.715843420878294}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06734291907829533
        size_b: 0.05089514424044585
        thickness: 0.017216430617351973
        pose: {x: 0.03705638992403118, y: 0.009332401094472309, yaw: 0.6292388500336488}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04255954390119179
        size_b: 0.0720999637936558
        thickness: 0.018022928656068356
        pose: {x: -0.04564477244343551, y: -0.074821108919475, yaw: -1.8688384072042463}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.044184502855371115
        size_b: 0.04763703121647404
        thickness: 0.016484782384963002
        pose: {x: 0.03071310382886097, y: -0.015091357034920844, yaw: 1.9882294787607897}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040966988952963766
        size_b: 0.05304436338851179
        thickness: 0.018404840301551546
        pose: {x: -0.13074820698852055, y: 0.07486886610728533, yaw: 2.108252629576648}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08029678386610598
        size_b: 0.0887066406642156
        thickness: 0.012905720190847373
        pose: {x: -0.0797763269098335, y: 0.0018294343644202904, yaw: -2.6387131505805965}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08672041408888392
        size_b: 0.04114603005862816
        thickness: 0.013394650611256158
        pose: {x: 0.12866167645672447, y: 0.07482967310807698, yaw: 0.30243325854366043}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08251237538514822
        size_b: 0.06584421304555804
        thickness: 0.01523081162424028
        pose: {x: 0.09785708638370957, y: -0.0024022577354851082, yaw: 2.37422431160845}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04077384471656682
        size_b: 0.07800090577768165
        thickness: 0.012011963689861923
        pose: {x: -0.06724461760948065, y: 0.08411440786286398, yaw: 1.104783868096689}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08121374661733537
        size_b: 0.0471308957925369
        thickness: 0.010587915104189626
        pose: {x: -0.11023952366315079, y: -0.060827662962544896, yaw: 1.5141933082779584}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08012673718962357
        size_b: 0.05740618053132386
        thickness: 0.01046697133339091
        pose: {x: -0.0025378101492350424, y: 0.0005371668421937092, yaw: 0.24604405329177137}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06964566660322828
        size_b: 0.05914611847929449
        thickness: 0.011796915727474568
        pose: {x: 0.07950879070663677, y: -0.06265343608571715, yaw: 2.3129700747465254}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05170052389921849
        size_b: 0.04527583361983955
        thickness: 0.013158798422578537
        pose: {x: -0.14425450238988038, y: 0.09903092319936568, yaw: 1.2738672253368053}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05903230615919262
        size_b: 0.07090064701214249
        thickness: 0.01880762643999357
        pose: {x: 0.05908525435842521, y: 0.0751229795899366, yaw: -2.9273762903568445}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07389650126764741
        size_b: 0.04524718636395085
        thickness: 0.017894225814544255
        pose: {x: 0.10345813671287138, y: -0.020384719069761956, yaw: 1.0849192656902025}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04482683511907975
        size_b: 0.048854220110518286
        thickness: 0.012574229351589732
        pose: {x: 0.08233169000995424, y: -0.08212296530070909, yaw: 0.4421158245039183}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06145927670164726
        size_b: 0.0848472384877828
        thickness: 0.018689725511611025
        pose: {x: -0.007607880133476491, y: 0.07388367668903253, yaw: 1.5087944255985501}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.043476654051038205
        size_b: 0.06337267983407271
        thickness: 0.019642548028433696
        pose: {x: -0.008278650983631841, y: -0.024352305838234778, yaw: -2.275804987232366}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.045109093227703956
        size_b: 0.040626235830369575
        thickness: 0.01865683418630809
        pose: {x: -0.140786993137832, y: 0.09991655291908622, yaw: 2.597112488179003}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07367840265287695
        size_b: 0.047234402702005795
        thickness: 0.019973177379842992
        pose: {x: -0.06118111106252376, y: -0.05584543559920324, yaw: -1.435680673539144}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09682485668730517
        size_b: 0.05372451091833581
        thickness: 0.010731216394122289
        pose: {x: -0.12381791062375061, y: 0.018990091632653, yaw: -2.3247565393810126}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07230934690494872
        size_b: 0.041230905924406314
        thickness: 0.015083474612789196
        pose: {x: 0.04601864727656116, y: 0.03601668281837564, yaw: 0.1382988367456841}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06326368560050316
        size_b: 0.09708489616187516
        thickness: 0.012254366101749119
        pose: {x: 0.12045548427343947, y: 0.08173041669649658, yaw: 0.5231977375519019}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07217093091577587
        size_b: 0.052370590303081624
        thickness: 0.017436129218609993
        pose: {x: 0.1085448285764529, y: -0.09022292733507345, yaw: -0.48809476944312946}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.051549633990311226
        size_b: 0.04336962936952493
        thickness: 0.01291807150159294
        pose: {x: 0.052399163304857665, y: -0.08034273935176978, yaw: 2.637305717709398}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07827750654249097
        size_b: 0.051833774628630015
        thickness: 0.01342604095729228
        pose: {x: -0.020658792131728027, y: -0.03917930129438242, yaw: -3.024911260920613}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08954680813323042
        size_b: 0.08793467543290484
        thickness: 0.012568353874264951
        pose: {x: -0.10852782274210145, y: 0.039644545949196364, yaw: 1.9732582884316017}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07232002987748484
        size_b: 0.0481529416029495
        thickness: 0.01218513659335082
        pose: {x: -0.05642998603520347, y: -0.06529320210882308, yaw: -3.0487045009346305}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04590252578999586
        size_b: 0.0960368152676147
        thickness: 0.01200662526239597
        pose: {x: 0.042937105153264266, y: 0.06990811580756282, yaw: 2.5958571053461634}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044550767785881115
        size_b: 0.07463464595707474
        thickness: 0.011248832237210314
        pose: {x: 0.13439380864583148, y: 0.0017717925104363264, yaw: 0.016322209875051286}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.043410545048126935
        size_b: 0.06567815524545702
        thickness: 0.015218528522545472
        pose: {x: 0.15375551771346, y: -0.09335732508279906, yaw: -3.114888997203035}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.063496283715093
        size_b: 0.06889131595653375
        thickness: 0.01588842636540286
        pose: {x: -0.14203032134457377, y: -0.08269477355041199, yaw: -1.27169851452774}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05356912885969452
        size_b: 0.084245805755495
        thickness: 0.010578759068590207
        pose: {x: -0.03248627808206897, y: -0.05595721280034603, yaw: 0.9434429926917511}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07408230065795043
        size_b: 0.08243078392170954
        thickness: 0.01513516879315802
        pose: {x: 0.10950871012371291, y: 0.013023725613028864, yaw: 0.9316739454131664}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09577519541860909
        size_b: 0.08586717158175367
        thickness: 0.010212570137370603
        pose: {x: -0.03270963969806623, y: 0.03223405527530385, yaw: 1.5769121385054676}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04629329216968726
        size_b: 0.07653647379720191
        thickness: 0.010915791330838198
        pose: {x: -0.06792420196600535, y: 0.11900697106280217, yaw: -1.1833274714705588}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05096985095412328
        size_b: 0.09701732536276608
        thickness: 0.01164656888773951
        pose: {x: 0.10495124297329964, y: -0.060801577929124245, yaw: -0.7347414780721477}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04754051273247284
        size_b: 0.04683857400770291
        thickness: 0.018953453626802133
        pose: {x: 0.09558703109678116, y: 0.08836195516811379, yaw: -2.599424109353074}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08820629652634848
        size_b: 0.06433012288310919
        thickness: 0.014271014192129195
        pose: {x: 0.10238513962665843, y: -0.08955651243440267, yaw: -0.9822743328586854}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052744852565354966
        size_b: 0.06935213323538297
        thickness: 0.019874490025219578
        pose: {x: -0.017471007200885347, y: 0.0262124790482631, yaw: 2.9932017581986416}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06301111992333715
        size_b: 0.04349269916093564
        thickness: 0.0175100500197222
        pose: {x: -0.13072069025273583, y: 0.09627056314897037, yaw: 1.7735148451565843}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060705596515023
        size_b: 0.09000872354076983
        thickness: 0.01239612512610595
        pose: {x: 0.05850571451186809, y: -0.01405837229542295, yaw: 0.12112909311569497}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06537580053499766
        size_b: 0.0423153725816086
        thickness: 0.010058272539630642
        pose: {x: 0.08515973822342057, y: 0.06446086989619229, yaw: -1.0549009877804925}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0584425091358456
        size_b: 0.060567826167752345
        thickness: 0.016535233720559445
        pose: {x: -0.06266387503204843, y: -0.029748433008322916, yaw: 2.824349050035945}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04988345016830588
        size_b: 0.05534850914306245
        thickness: 0.017859027107047093
        pose: {x: 0.1513399423631084, y: 0.09582654565504237, yaw: 1.210948309278221}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09860780243363691
        size_b: 0.06246697069820473
        thickness: 0.014143982439159758
        pose: {x: 0.030011715381909693, y: -0.0890469247632503, yaw: -1.5961585258625257}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05300980104611482
        size_b: 0.09698738085387387
        thickness: 0.013150970458319644
        pose: {x: 0.04735160122717602, y: 0.024647439965059886, yaw: 0.8539862823750033}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04161399468876853
        size_b: 0.08374035211865202
        thickness: 0.017869604223693405
        pose: {x: 0.16162126604340812, y: -0.003736710804664256, yaw: -2.9558328173497137}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08343469292517335
        size_b: 0.09860938039541745
        thickness: 0.018890144995973187
        pose: {x: -0.05605360358714054, y: -0.026569062762983847, yaw: -2.7552319347154133}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09579178455192355
        size_b: 0.04784502750721758
        thickness: 0.012194635565357527
        pose: {x: 0.09187415210997432, y: -0.07685830239940966, yaw: 2.3204424520448397}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08689571893173342
        size_b: 0.08168228711800296
        thickness: 0.019787006424922794
        pose: {x: 0.0695503100219105, y: 0.01699616389607972, yaw: -1.2193194759958286}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08132974228633738
        size_b: 0.056004089959935804
        thickness: 0.01825119894498027
        pose: {x: 0.12348575038465967, y: -0.05776728706119062, yaw: -0.8716505863965374}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08288052649255491
        size_b: 0.092615069672562
        thickness: 0.01914617993989875
        pose: {x: -0.026366349600003086, y: -0.03600321340004539, yaw: -1.34306426034823}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07023240620593743
        size_b: 0.04565373450966781
        thickness: 0.01928096893700745
        pose: {x: -0.006178722299577805, y: -0.08757944366520143, yaw: -2.560006945736986}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04611413370471176
        size_b: 0.09900455941431402
        thickness: 0.013945695479476234
        pose: {x: -0.04148283670984251, y: 0.10680832101080101, yaw: 2.4226117848197237}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06758211477198946
        size_b: 0.0694601045186639
        thickness: 0.019972779118150246
        pose: {x: -0.13435970263355196, y: -0.07936068598050829, yaw: -0.33920655750170603}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04047421450375333
        size_b: 0.048225491460687095
        thickness: 0.012284492745550634
        pose: {x: -0.13285945473145308, y: 0.12186907479555703, yaw: -0.7020501820390135}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08071906089374481
        size_b: 0.07127728750372589
        thickness: 0.01663871864533109
        pose: {x: -0.027488864547631303, y: 0.024214832488007598, yaw: 2.5168027513114506}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.044922690570862324
        size_b: 0.08475381294790271
        thickness: 0.012014200874794575
        pose: {x: 0.13515123733216675, y: -0.059777980726615, yaw: 1.4627525215127664}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0827851510864924
        size_b: 0.09029203903116581
        thickness: 0.018785428821766446
        pose: {x: -0.039185150053786866, y: -0.08306125661064652, yaw: -1.5985481177119967}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08102245476043225
        size_b: 0.08632184309054308
        thickness: 0.01150032384696897
        pose: {x: 0.10894568775450744, y: 0.0888413749200358, yaw: 0.27644284138348363}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0554650991695621
        size_b: 0.06164325710141727
        thickness: 0.010711531629090365
        pose: {x: -0.10856947687646991, y: 0.07085630995960676, yaw: -0.5397922022261672}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07438496283295656
        size_b: 0.046015517397193444
        thickness: 0.01254790361569671
        pose: {x: 0.042391865040369875, y: -0.06060132557990569, yaw: 1.4495230041944378}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09727671321396422
        size_b: 0.05416735940738897
        thickness: 0.013938948339560662
        pose: {x: -0.055981584570896775, y: -0.06098124342037402, yaw: -0.3711311569070497}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04544259029660158
        size_b: 0.08078759802665865
        thickness: 0.016434401570676598
        pose: {x: -0.09728931550167123, y: 0.0577897896971378, yaw: -0.7555704239272139}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09569152608808326
        size_b: 0.09504974515999778
        thickness: 0.019282917941125487
        pose: {x: 0.10106570865547568, y: 0.030998611286343847, yaw: -2.075735129532126}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09642776942193385
        size_b: 0.06919414055024878
        thickness: 0.014569648861987482
        pose: {x: -0.015467244351850512, y: 0.064418665830587, yaw: 2.8945209648470582}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08270021908116754
        size_b: 0.08774414831782193
        thickness: 0.018048938503518283
        pose: {x: 0.1259939889280338, y: -0.050577812852725126, yaw: -0.8117203811541298}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04303189136292616
        size_b: 0.09419190708378468
        thickness: 0.016888078908819777
        pose: {x: 0.03644238253627091, y: 0.061080844166435055, yaw: -0.7111226515302986}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06393128005866824
        size_b: 0.048872231503759536
        thickness: 0.019077510422323925
        pose: {x: -0.14223184980069573, y: 0.07795368170208125, yaw: 1.8640013855315392}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04302116638746776
        size_b: 0.08926087136162497
        thickness: 0.019784513806843915
        pose: {x: 0.11936670168345062, y: 0.04759775501049063, yaw: -0.553115001092348}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0764302669283409
        size_b: 0.08276233418459075
        thickness: 0.015515585073692481
        pose: {x: -0.12621111774413485, y: -0.07598971813300946, yaw: 1.2584356263910657}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08536224943878559
        size_b: 0.08054405659189696
        thickness: 0.01751079035462539
        pose: {x: 0.09113168072370184, y: -0.09344829512547326, yaw: -1.661979260698992}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08147810373089925
        size_b: 0.08566561265948386
        thickness: 0.014332281477666287
        pose: {x: -0.07290021483063977, y: 0.01063918460232502, yaw: -2.1123115398843058}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09247080180289718
        size_b: 0.06601735951879666
        thickness: 0.013273494210710978
        pose: {x: -0.0445896839527167, y: 0.03395589157780585, yaw: 3.0343327977787595}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0748107163395085
        size_b: 0.0451697081212105
        thickness: 0.010845978454374737
        pose: {x: 0.05666826347582993, y: 0.0031227556986244964, yaw: 2.210947341729547}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04402482037614239
        size_b: 0.06561969146747262
        thickness: 0.010406265024212697
        pose: {x: -0.14837258191605052, y: 0.0445944725077182, yaw: -1.5340217725052447}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04163985911423782
        size_b: 0.05895396484285701
        thickness: 0.014679659893197706
        pose: {x: -0.12816459120046658, y: -0.10946272734841049, yaw: 0.43369270815489847}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05097194673183021
        size_b: 0.06377482644420884
        thickness: 0.018430344118455576
        pose: {x: 0.107883283498137, y: 0.09283372889981145, yaw: -2.4129371015415475}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04755878193688491
        size_b: 0.0424262377394811
        thickness: 0.01654438931593272
        pose: {x: 0.1312402545345954, y: -0.06290686402306901, yaw: 2.548798819395941}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08365161830305742
        size_b: 0.05814840673477156
        thickness: 0.019903754921240573
        pose: {x: 0.07824655646445364, y: -0.0768847502579353, yaw: -1.4520601287103652}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.042722183869363814
        size_b: 0.04063843675986498
        thickness: 0.019392387692983536
        pose: {x: 0.07881072899687061, y: -0.0031681097391486335, yaw: 1.9056078246018}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08163216070311655
        size_b: 0.04060461019556031
        thickness: 0.019758695173374752
        pose: {x: 0.0021780178160195895, y: 0.027428263978217626, yaw: -1.5173888700163611}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04800954256642523
        size_b: 0.08700766587575731
        thickness: 0.01911701489023642
        pose: {x: -0.08109752117942626, y: -0.016276607877062282, yaw: 1.9359523150105034}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08343638144452839
        size_b: 0.045307808929987294
        thickness: 0.012858155780713459
        pose: {x: -0.0713511630116659, y: 0.0742190348875017, yaw: 2.252001338198016}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06550864933142417
        size_b: 0.06488381529956022
        thickness: 0.010683328728049259
        pose: {x: 0.04379042744578934, y: 0.08751263416726854, yaw: 2.907280033170557}
        target: true
        density: 700.0
