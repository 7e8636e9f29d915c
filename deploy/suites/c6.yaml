suite: c6
version: 1
seed: 2006
generator: "make_suites v1: challenging_scene(n_objects=6, n_targets=2, shapes=default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04042409981672887
        size_b: 0.04179807075530027
        thickness: 0.01785235933573686
        pose: {x: 0.1565838046958606, y: -0.03267610932468592, yaw: -2.804990073296009}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.055083693112671986
        size_b: 0.06658510651963591
        thickness: 0.01725799673891041
        pose: {x: -0.1280497819821138, y: 0.08194409701352623, yaw: -0.9212666303754169}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06977577743490494
        size_b: 0.06136832121561786
        thickness: 0.01581748145767126
        pose: {x: -0.008878458574748255, y: 0.09007149409400178, yaw: -2.3018344898912377}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08624155550363186
        size_b: 0.08212765285757105
        thickness: 0.01191731919851763
        pose: {x: 0.011148149500659066, y: -0.029323837396760824, yaw: 0.617715227019302}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08845488273038682
        size_b: 0.049531882525433474
        thickness: 0.016392999087635002
        pose: {x: 0.12485271648632165, y: 0.08319976069720361, yaw: -2.8147811857501432}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08855209883197526
        size_b: 0.07641073100514685
        thickness: 0.017886776733196098
        pose: {x: -0.14578100077842507, y: -0.009193264279391239, yaw: 2.6863726752440504}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06313929157758057
        size_b: 0.05843327130136873
        thickness: 0.015471317507858285
        pose: {x: -0.0360066508881837, y: 0.09865991584924554, yaw: -0.4031016183678422}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04163656253688077
        size_b: 0.07449949650762
        thickness: 0.019626547360040204
        pose: {x: 0.03398730990036486, y: 0.030614886142222193, yaw: -3.0362963996256718}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0502771756541652
        size_b: 0.07969020994069928
        thickness: 0.018713525115597512
        pose: {x: 0.13678933280457778, y: -0.050654410003835, yaw: -2.8456090073029676}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.040343261512244065
        size_b: 0.05265718030438174
        thickness: 0.01939416377835005
        pose: {x: 0.07191767200515539, y: -0.0472353385460802, yaw: -1.7693083521424646}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08247844099046449
        size_b: 0.06554899380965579
        thickness: 0.019863034945781337
        pose: {x: -0.03256242654906916, y: 0.02204223605401856, yaw: -2.6864251860197874}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08026628909974842
        size_b: 0.08423901323866309
        thickness: 0.01459231883089394
        pose: {x: -0.11904446937342025, y: -0.05303778353287786, yaw: 0.801188135639388}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0542591845583049
        size_b: 0.09760497485430636
        thickness: 0.019650978041303054
        pose: {x: -0.0366750721609623, y: 0.012430402924728495, yaw: -0.8411987803059073}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07275206928144066
        size_b: 0.05385446658054311
        thickness: 0.01696509434901286
        pose: {x: -0.08753866658221895, y: 0.06779153374008237, yaw: -2.5154405014472774}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06761411838266446
        size_b: 0.061201310221755595
        thickness: 0.01341786788066027
        pose: {x: -0.1042964612205254, y: -0.053407628908625354, yaw: 2.40201327252698}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04899336465145835
        size_b: 0.0896136815128017
        thickness: 0.015878501383971746
        pose: {x: 0.020856555096234616, y: -0.07517481624489307, yaw: 2.1803189761197395}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06175663726394009
        size_b: 0.08597193946247919
        thickness: 0.015826385296497925
        pose: {x: 0.13272860585093563, y: -0.05985832225603606, yaw: 2.4424142840831786}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06255639567810024
        size_b: 0.06115442757940614
        thickness: 0.017189477254333382
        pose: {x: 0.05366810074886514, y: 0.005132170486034541, yaw: 2.187243756513956}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07330352653700489
        size_b: 0.08330159424527586
        thickness: 0.011729837948668007
        pose: {x: 0.07965868531658264, y: 0.03893807775279552, yaw: -0.597344634954891}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06029036486082731
        size_b: 0.08996951935642317
        thickness: 0.01896048820493973
        pose: {x: -0.12352962793733838, y: 0.01869929339294324, yaw: -2.8738521998596975}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05684417319142929
        size_b: 0.08861544083302686
        thickness: 0.018967928687114964
        pose: {x: -0.026675186669042866, y: -0.02014672211639741, yaw: 0.4603996083165467}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07281066750843063
        size_b: 0.09318458831544743
        thickness: 0.01723251102872847
        pose: {x: -0.03962707083589805, y: 0.09939618290083614, yaw: 2.990280499442826}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04400013269070707
        size_b: 0.04773185058499276
        thickness: 0.013415602302418027
        pose: {x: 0.1532120479396064, y: -0.043512530844595554, yaw: 2.1901610106127753}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09895727557165601
        size_b: 0.09819510277876195
        thickness: 0.0122559707057582
        pose: {x: 0.05946657221224699, y: -0.07945167863042596, yaw: -0.12065593015835452}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.050340543344078115
        size_b: 0.0998481950101768
        thickness: 0.016086279528943044
        pose: {x: -0.0820299824670723, y: 0.05175215310174289, yaw: -1.9422314286899829}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04300459923057561
        size_b: 0.0628269657179191
        thickness: 0.010987314929884298
        pose: {x: -0.04684889449842353, y: -0.029656547200214337, yaw: 2.00625349756492}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06216643354604852
        size_b: 0.042147970426355444
        thickness: 0.016617753257195732
        pose: {x: -0.006546918829413426, y: -0.11186012151668896, yaw: 1.774498815695332}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04542325014543445
        size_b: 0.08017701684286944
        thickness: 0.013209931066342039
        pose: {x: -0.1330215068435907, y: 0.053959071565945815, yaw: -3.1036712458359763}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08243274473684854
        size_b: 0.04489019482464015
        thickness: 0.01476915427226452
        pose: {x: -0.12861015468591497, y: 0.11023721741414118, yaw: -0.6099571005803037}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04001240966618187
        size_b: 0.04913481401803509
        thickness: 0.018506986792661113
        pose: {x: -0.07547689625841919, y: -0.10821526481160984, yaw: -1.5609213763863121}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09576388208841047
        size_b: 0.07291754097520625
        thickness: 0.0193791929260973
        pose: {x: 0.032257228127937965, y: -0.008079115274951948, yaw: 0.5395058537520612}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06272936891609203
        size_b: 0.06870715964264525
        thickness: 0.012019655028452429
        pose: {x: 0.05814013924473846, y: 0.08943859018544581, yaw: -2.5459872714764247}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09931536718651787
        size_b: 0.05816021175791232
        thickness: 0.019393246670129524
        pose: {x: -0.030145192503894108, y: -0.09801008632573235, yaw: 2.1699256777718574}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.041036158605218837
        size_b: 0.05577772759108569
        thickness: 0.010214234317513808
        pose: {x: 0.11427630175327566, y: -0.019148414020630694, yaw: -0.6689786462923761}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0904998406384906
        size_b: 0.09283630761512755
        thickness: 0.019243027297271915
        pose: {x: -0.041263399859443335, y: 0.10587867340890472, yaw: 0.6297386803809624}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07397156353954908
        size_b: 0.056021434101529655
        thickness: 0.018295233521633234
        pose: {x: 0.10976674296418204, y: -0.09529812917185511, yaw: -0.2605643842084375}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09677145287336139
        size_b: 0.08318231013999278
        thickness: 0.0164780076753241
        pose: {x: 0.1262993148739757, y: -0.061086901061676496, yaw: 1.658508137174942}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0814724024731078
        size_b: 0.08627461945677031
        thickness: 0.017255476410562673
        pose: {x: 0.02694165203081369, y: 0.08073243907033156, yaw: -1.0161249077009376}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0824149947190611
        size_b: 0.08986999974666737
        thickness: 0.01283045494083602
        pose: {x: 0.035503560243993815, y: -0.05030972965523438, yaw: -1.2496787507014655}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06389284448371452
        size_b: 0.07556638691052422
        thickness: 0.010486818838297626
        pose: {x: -0.1339680163928624, y: 0.02112715581309843, yaw: 1.9921979347539933}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08856992058716286
        size_b: 0.04811175195524629
        thickness: 0.016989628150943344
        pose: {x: -0.0933772606762983, y: -0.0643686704075136, yaw: -1.5127791427892334}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07225496141081338
        size_b: 0.06161157214874705
        thickness: 0.013864508884291495
        pose: {x: -0.08558464426877055, y: 0.08937353673792382, yaw: 2.9701824865164586}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04957127307191195
        size_b: 0.06948014657754809
        thickness: 0.01568949830109978
        pose: {x: -0.07264148920416397, y: -0.04214894416048365, yaw: 0.04411626253918577}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09524974469361076
        size_b: 0.04435150412859945
        thickness: 0.018577357673331935
        pose: {x: -0.029456873944081363, y: 0.03648271237672002, yaw: -1.4562288954964755}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08138947223222331
        size_b: 0.05280718564377999
        thickness: 0.019929153076945934
        pose: {x: 0.10224242960662724, y: -0.028840240388936646, yaw: 2.82738861570728}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.051149035215363965
        size_b: 0.08670359113313406
        thickness: 0.019208598192032127
        pose: {x: -0.0789703338577352, y: 0.1078476752398344, yaw: -0.2637076587191478}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.061190216272205875
        size_b: 0.05037423471521059
        thickness: 0.014650978330962365
        pose: {x: -0.005760546185462387, y: 0.10423712113754904, yaw: -2.5634499525139858}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07963984052706236
        size_b: 0.048766338456912445
        thickness: 0.017845479786468034
        pose: {x: 0.05678755873583067, y: 0.04474145774993206, yaw: -1.477406843779067}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05592792156838278
        size_b: 0.07741099635557025
        thickness: 0.011804364763921653
        pose: {x: -0.12267215349060132, y: 0.10665218051790815, yaw: 1.5463788659480269}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04342258240380477
        size_b: 0.07652890963920234
        thickness: 0.011391924807020781
        pose: {x: 0.007900038323787412, y: -0.025080101423819418, yaw: -0.8761862003253502}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041776037651493576
        size_b: 0.06266449183603919
        thickness: 0.01439842618390818
        pose: {x: -0.12932868530427033, y: 0.024787729963702404, yaw: -1.0081874660990948}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05805273176908601
        size_b: 0.07429303152742525
        thickness: 0.016311111363997873
        pose: {x: -0.05187360852529557, y: 0.0349783338585267, yaw: -2.219685730577208}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04117715747068537
        size_b: 0.0526168108626799
        thickness: 0.010738605450999205
        pose: {x: 0.15328855161417262, y: -0.03359918926939716, yaw: -1.7260926815485291}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07906666480667213
        size_b: 0.04778338291466988
        thickness: 0.019855536961681942
        pose: {x: 0.0021332323769447555, y: 0.0553799350717365, yaw: 1.3982539590625809}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07231517892832018
        size_b: 0.04641477485775278
        thickness: 0.0181774064499607
        pose: {x: 0.05728963006087778, y: -0.07046489617516295, yaw: -0.6501191049591943}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09983596560900487
        size_b: 0.05745570696811956
        thickness: 0.015871171496425
        pose: {x: -0.05689247014794763, y: -0.03092154878098914, yaw: -3.124330231734634}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05265467758219815
        size_b: 0.07832320351549406
        thickness: 0.016808902711629638
        pose: {x: 0.11496619438293407, y: 0.06743263446935754, yaw: 1.047681001816077}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05862835894644225
        size_b: 0.06631056028630516
        thickness: 0.01800755659597545
        pose: {x: -0.019476863786220655, y: -0.07644589411745885, yaw: 1.6359862337426572}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.055486350364623405
        size_b: 0.04330155114557729
        thickness: 0.01804410368838285
        pose: {x: -0.030082289226557403, y: 0.07535486631371005, yaw: -1.7965096799120641}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041708994930991054
        size_b: 0.09074249701649112
        thickness: 0.016696085983715293
        pose: {x: 0.06546433161777646, y: 0.05532824826247251, yaw: 1.165900267208957}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08008325920993131
        size_b: 0.0481139187753541
        thickness: 0.015339209032454571
        pose: {x: 0.06888454643764352, y: -0.07891937769599089, yaw: 0.3381753323483303}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.058267718919395445
        size_b: 0.08775419421204751
        thickness: 0.016930669245997433
        pose: {x: 0.07834294011392606, y: -0.010789603799759115, yaw: 1.5782160411938095}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05826841305755745
        size_b: 0.04382880670957501
        thickness: 0.017552764903892872
        pose: {x: 0.14956050222585324, y: -0.07390148746179981, yaw: 2.806759082106023}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052739334374364066
        size_b: 0.062438947994388885
        thickness: 0.016689140876307886
        pose: {x: -0.07712683031496631, y: 0.042588185026745495, yaw: -2.4895214997687245}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04798907149381897
        size_b: 0.08877637255001417
        thickness: 0.015783168329499796
        pose: {x: -0.07097570231978434, y: 0.10329768644625296, yaw: 0.7170229737655909}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05549907305388706
        size_b: 0.06181180825216116
        thickness: 0.018428809552321262
        pose: {x: 0.01857296581309852, y: 0.047806178800555675, yaw: -1.1935308581263646}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08434891458602055
        size_b: 0.07185483529728115
        thickness: 0.01670731551781397
        pose: {x: 0.08138331493124507, y: -0.09860385494618008, yaw: 0.7201628087741736}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08865548384813966
        size_b: 0.07398168694190521
        thickness: 0.016463391585355158
        pose: {x: 0.04467106360852702, y: -0.008530747893438828, yaw: -2.355462302719195}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06375427269296777
        size_b: 0.0946799015345938
        thickness: 0.019838668000077303
        pose: {x: -0.037638027354438164, y: -0.09434286063607525, yaw: 3.0112136720517846}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09201741401206603
        size_b: 0.0684834455413357
        thickness: 0.013169619162330788
        pose: {x: 0.13209207258737513, y: 0.009591824117116513, yaw: -0.3251082515012955}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04855949237566634
        size_b: 0.07609929073997929
        thickness: 0.01246530013313804
        pose: {x: 0.03128355054501907, y: 0.07503500901179913, yaw: -0.18422074307241898}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09584284618283348
        size_b: 0.043404929326893806
        thickness: 0.015615824527579423
        pose: {x: -0.027036690719532984, y: 0.06823575281656792, yaw: -0.6336651730612277}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07600081691795998
        size_b: 0.07611572578779087
        thickness: 0.01716501157886948
        pose: {x: -0.11543096096014792, y: -0.006791020805650139, yaw: -1.4744117611766574}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05154685053821265
        size_b: 0.06655601877947316
        thickness: 0.010376450960452649
        pose: {x: 0.0027924698280483995, y: -0.08070567799932919, yaw: -2.441643367013369}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0416280624932206
        size_b: 0.08638168242111405
        thickness: 0.013570753230924458
        pose: {x: -0.0519994077312365, y: 0.08289832784679534, yaw: -0.4640746577730481}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.062478298766425494
        size_b: 0.06396358281632072
        thickness: 0.013339318075197245
        pose: {x: -0.04003654544293159, y: 0.011552279516210934, yaw: -1.0211130305397615}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0536797786525921
        size_b: 0.08742359904209865
        thickness: 0.01212594834417342
        pose: {x: 0.08778628492926223, y: 0.003966278983450094, yaw: -0.5487235714129404}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06367594796725601
        size_b: 0.045979947088793785
        thickness: 0.011139228834105133
        pose: {x: -0.1290639062496345, y: 0.07541717680372508, yaw: -0.44469313854648407}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07710493094880748
        size_b: 0.09642833148635135
        thickness: 0.01881867841674932
        pose: {x: 0.14116918343392099, y: 0.009441940723385764, yaw: -1.2173932983051492}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06342949370363363
        size_b: 0.0653288623523342
        thickness: 0.01979384545255578
        pose: {x: -0.14814195718104153, y: -0.007886603516323393, yaw: 3.1328755301662117}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04279655958228288
        size_b: 0.0874011887634942
        thickness: 0.012891277901366575
        pose: {x: 0.0594153189145869, y: 0.02079991488183336, yaw: 1.143194052687015}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06819517923272841
        size_b: 0.08483952749288261
        thickness: 0.01656928208920929
        pose: {x: -0.14344550482046656, y: 0.058732165905880256, yaw: 0.3726593053793281}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05915908997512271
        size_b: 0.08176757363882281
        thickness: 0.013143164149730326
        pose: {x: 0.09763064765607546, y: -0.08386466040412166, yaw: -2.1698802833691753}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0587743452506313
        size_b: 0.07987738458231376
        thickness: 0.016989644771861285
        pose: {x: 0.061601811758534665, y: 0.08221771234144364, yaw: 0.6942271341745445}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09411858848416357
        size_b: 0.06074823951479737
        thickness: 0.010653085752449738
        pose: {x: 0.02760798833118433, y: 0.004058410567112175, yaw: -2.831748109021843}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07752118838830005
        size_b: 0.06964647159807619
        thickness: 0.01732971723313879
        pose: {x: 0.11052128640141648, y: -0.012743928122598244, yaw: -2.7411364017832742}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05915579448805395
        size_b: 0.051445958169833536
        thickness: 0.019693230511838772
        pose: {x: 0.08611747798653988, y: -0.08897223457029321, yaw: 1.1592945255592495}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07634802441465466
        size_b: 0.08380952135950544
        thickness: 0.010238729840942446
        pose: {x: 0.011932769677535308, y: 0.09040632013757997, yaw: -0.6500188344991145}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.047173065958834366
        size_b: 0.04392376086390826
        thickness: 0.01693784237376063
        pose: {x: 0.15350578583469493, y: -0.07054462358350878, yaw: 2.2609167630541815}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06467387236173877
        size_b: 0.09296124909571801
        thickness: 0.011721396293602214
        pose: {x: -0.12353932205107157, y: 0.0830201409284454, yaw: -1.0182473457759809}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04836953957950548
        size_b: 0.06109798686149126
        thickness: 0.012666879345267253
        pose: {x: -0.020375610941250483, y: -0.011017206489829342, yaw: 2.2798088548689917}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08276584522684347
        size_b: 0.04519969337298017
        thickness: 0.01880048608985857
        pose: {x: 0.10549530415806496, y: -0.06213074204122033, yaw: 3.0957963996592213}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05010315488034153
        size_b: 0.053327244572199776
        thickness: 0.019730289745528408
        pose: {x: 0.11168759372098257, y: 0.05341572649202169, yaw: 2.700397943326852}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06498913296197865
        size_b: 0.04671736191800636
        thickness: 0.010538329673334897
        pose: {x: -0.018807527923774936, y: 0.1070159953372763, yaw: 0.9357612419596277}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06618646818961615
        size_b: 0.05564096958928769
        thickness: 0.016146187338834155
        pose: {x: -0.014893821986902978, y: -0.0684460048389568, yaw: -0.7398507357676483}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.047294746748563744
        size_b: 0.0854813235341989
        thickness: 0.015158835514229363
        pose: {x: -0.008607406908778176, y: 0.0421804844459151, yaw: -0.35663094530011463}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0519964483880437
        size_b: 0.06199835263442058
        thickness: 0.018519951431454924
        pose: {x: 0.06068607251397043, y: 0.07054849195099011, yaw: 0.24786642818684612}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.059238851024225624
        size_b: 0.09525151041573221
        thickness: 0.018202478383120953
        pose: {x: -0.002483427136303007, y: -0.1079258964889132, yaw: 2.0876752855498397}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05370477741090839
        size_b: 0.09939143097407388
        thickness: 0.017834311131007256
        pose: {x: 0.15554554385098995, y: -0.024423415388902872, yaw: -3.0891512903068272}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08883309760888958
        size_b: 0.04097670816757495
        thickness: 0.016753436590665714
        pose: {x: 0.08639495744402567, y: -0.1049120198870915, yaw: -0.15039305680678838}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09385077093128638
        size_b: 0.05295171623184592
        thickness: 0.013236610074896522
        pose: {x: 0.05190922147043153, y: -0.020859269885277518, yaw: 0.021681281664579277}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07570251615530893
        size_b: 0.04655626681795444
        thickness: 0.011167951043351493
        pose: {x: -0.008308987881762132, y: 0.042028265639768636, yaw: 1.4663895593370553}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06731795878675313
        size_b: 0.07611697045565605
        thickness: 0.018888983824415617
        pose: {x: 0.1181520163452826, y: 0.0189206469683541, yaw: 2.2318619013450647}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07805864318898906
        size_b: 0.08720300438535325
        thickness: 0.01289415790838854
        pose: {x: -0.0545388486885715, y: -0.029622528079373524, yaw: 0.5002871447528587}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.058958434897020226
        size_b: 0.08084370815279429
        thickness: 0.0173102177228253
        pose: {x: 0.028046161090021025, y: -0.1035278398591058, yaw: -0.3098016728655013}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06991133605534218
        size_b: 0.09438773599155409
        thickness: 0.010935182303013154
        pose: {x: 0.02120824829466248, y: 0.10721835047843306, yaw: 1.1791163110446075}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07160890536172433
        size_b: 0.064249145835735
        thickness: 0.011786774434427013
        pose: {x: 0.017263493596531426, y: 0.03263822516673992, yaw: -3.106327359993441}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.055268342236358556
        size_b: 0.09250613737527995
        thickness: 0.019754815299179176
        pose: {x: -0.06488762757110009, y: -0.10765771223699575, yaw: 0.345413578240354}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05913124442546058
        size_b: 0.053796850373912776
        thickness: 0.011656744739766911
        pose: {x: 0.029619603423347546, y: 0.08803160605709676, yaw: -0.13619642608280902}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09133117572740226
        size_b: 0.045043321937114904
        thickness: 0.016081934171000074
        pose: {x: 0.0052694288887579765, y: 0.018622273194922295, yaw: 0.25138749980878883}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06494485748158718
        size_b: 0.09405136703341746
        thickness: 0.012909380531556132
        pose: {x: -0.08915608307895183, y: 0.012154149019228566, yaw: 0.49813475013910624}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09483456857570095
        size_b: 0.08045626105530743
        thickness: 0.010207290247487368
        pose: {x: 0.09610048009782106, y: 0.020997957594439995, yaw: -1.4772957749644857}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08437396171571324
        size_b: 0.04302721225331767
        thickness: 0.013243810598092128
        pose: {x: -0.09707493298799197, y: -0.08612063824014153, yaw: 0.32565878422597017}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.060127111211745354
        size_b: 0.07898079437727686
        thickness: 0.011012742155676084
        pose: {x: -0.09462686534843326, y: 0.10806493336344754, yaw: 1.4464310112518604}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0581258034831018
        size_b: 0.06808864293487882
        thickness: 0.010015805700237513
        pose: {x: 0.05321261087651271, y: 0.07948024731894474, yaw: 0.0669848367652861}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04642547121282794
        size_b: 0.0570887993579248
        thickness: 0.010235946068234312
        pose: {x: -0.13378567937802727, y: 0.09842990992075613, yaw: -2.6714781924945044}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05256967416607855
        size_b: 0.06767424277354465
        thickness: 0.018160828630303917
        pose: {x: 0.07253312207778337, y: -0.01129101259404855, yaw: -2.5939736716357067}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09527635395551895
        size_b: 0.05977363394449277
        thickness: 0.014295496803603785
        pose: {x: -0.045665176691538197, y: 0.04791419844022573, yaw: -1.1632029009821852}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.043109396915724414
        size_b: 0.04833085359257298
        thickness: 0.0182369109144226
        pose: {x: 0.12347973128521408, y: 0.0002699204594816384, yaw: 0.6637016585438493}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08057678030561377
        size_b: 0.08957917735928178
        thickness: 0.01283463591144339
        pose: {x: -0.1350424440568554, y: 0.02347713501572546, yaw: 0.14335585004962859}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09492197111992197
        size_b: 0.09930460779628447
        thickness: 0.014664570720251471
        pose: {x: -0.05732747234539583, y: 0.08423182224614745, yaw: 0.5882544791179645}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04514538596888927
        size_b: 0.09621162071948555
        thickness: 0.018478777184716275
        pose: {x: 0.11298480725959135, y: -0.08217904735483617, yaw: 2.1591455823391}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.056439949688242605
        size_b: 0.09832383070054057
        thickness: 0.019422582889385576
        pose: {x: -0.05245268311464363, y: -0.0019482468404508069, yaw: -1.5008264947763212}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06711739281606133
        size_b: 0.09034864841109298
        thickness: 0.018927203522751568
        pose: {x: 0.012436329471498971, y: -0.02647701812429902, yaw: 0.37052681437307733}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04487160608996668
        size_b: 0.04341266273955734
        thickness: 0.01689112581855074
        pose: {x: 0.009859809350995508, y: -0.09366624588940131, yaw: -2.396164086425222}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.053621316301361674
        size_b: 0.04022214620859198
        thickness: 0.015028732154334671
        pose: {x: -0.05247485993656209, y: -0.10082076183204333, yaw: -1.4505857975807914}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09929624971551587
        size_b: 0.0739486797418416
        thickness: 0.015705409562742113
        pose: {x: 0.02197658910544678, y: -0.06504138403922481, yaw: 0.13631465365512874}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05113928494993023
        size_b: 0.057648167937823326
        thickness: 0.01741619012347142
        pose: {x: 0.0665173410587969, y: 0.1022394515637882, yaw: -0.40698551000302263}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.050943147654950484
        size_b: 0.06537078129125246
        thickness: 0.018037493458213864
        pose: {x: -0.08501518329528088, y: -0.000686605177928068, yaw: -0.9146920170454562}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0669474800521933
        size_b: 0.05079165305778802
        thickness: 0.013270251047895488
        pose: {x: 0.1452333692250478, y: 0.0170982627109264, yaw: 1.0241769865880164}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06578698479608568
        size_b: 0.05035498704286491
        thickness: 0.016597097808750235
        pose: {x: 0.07498804583947602, y: 0.024085453458619094, yaw: -2.847190177994939}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04376890043144081
        size_b: 0.06041509743629339
        thickness: 0.017232919330261193
        pose: {x: 0.11087120668241983, y: -0.06767327154503142, yaw: 0.17803478691683727}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07213934181801249
        size_b: 0.06267628290689095
        thickness: 0.019923399173773594
        pose: {x: -0.0617915679230821, y: -0.05334986215018715, yaw: -2.264794518575018}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09000709869278772
        size_b: 0.09711599690873882
        thickness: 0.010463415659489843
        pose: {x: 0.09348469412440757, y: -0.07644340050262459, yaw: 1.4933190095627191}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04129411024938109
        size_b: 0.06948719325563622
        thickness: 0.018331990563238473
        pose: {x: 0.04122278556538672, y: 0.017241710765181884, yaw: 2.1392543129635957}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.059057740648360044
        size_b: 0.06231850687248656
        thickness: 0.012640070762756401
        pose: {x: 0.13150163848262497, y: 0.016677908135091447, yaw: -1.9297049934868602}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06522838290267322
        size_b: 0.08824978560215944
        thickness: 0.018781864320472384
        pose: {x: 0.04190468384782222, y: 0.08737521531565429, yaw: -1.8247113480369175}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09647952610964458
        size_b: 0.09001508242908249
        thickness: 0.015883410539453812
        pose: {x: -0.0506087878432286, y: 0.038071647813897075, yaw: -2.0473679323340326}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07945591355394997
        size_b: 0.04907279524017827
        thickness: 0.0168352331575787
        pose: {x: -0.12269702463583138, y: -0.00990984930986756, yaw: 2.056707065409542}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04452104804407237
        size_b: 0.0447633067722194
        thickness: 0.014640801392421628
        pose: {x: 0.006247742244272797, y: 0.06629675611858156, yaw: -2.744589732354618}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05462628362552356
        size_b: 0.0489638655264914
        thickness: 0.012649572127030613
        pose: {x: -0.1286332700546815, y: -0.09642219917293011, yaw: -0.7320263213080236}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.057960047754092914
        size_b: 0.07847472818219497
        thickness: 0.013704148168575384
        pose: {x: 0.01829382149672537, y: 0.008257148973710243, yaw: -1.5217223359121381}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05730167846742361
        size_b: 0.05904956989586493
        thickness: 0.018012739931060416
        pose: {x: 0.08868885416521352, y: 0.009351623808959025, yaw: -0.17464044303916726}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08795157219431926
        size_b: 0.04968288915107433
        thickness: 0.015996744103114652
        pose: {x: -0.05072343993041051, y: -0.09215827872055603, yaw: -1.6660954798783796}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07011098757573876
        size_b: 0.07294859542721085
        thickness: 0.014226915174182824
        pose: {x: 0.1553926548635527, y: -0.07293413872948534, yaw: -0.6673239971799267}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054479353329897603
        size_b: 0.06725599671676585
        thickness: 0.01750001435434019
        pose: {x: -0.024014452756850727, y: 0.10014928979757054, yaw: -1.0230452854592054}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05949932379115319
        size_b: 0.0835993901349929
        thickness: 0.017057802229855576
        pose: {x: 0.09329923088988219, y: 0.09890416675847631, yaw: 2.7663976582294225}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06978835205906588
        size_b: 0.08673643361831715
        thickness: 0.011862233153697239
        pose: {x: -0.013823021152299969, y: -0.045052691398016737, yaw: -1.528966959893052}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05374963694269882
        size_b: 0.04025152154472269
        thickness: 0.019933565027446604
        pose: {x: -0.14643600726023198, y: 0.11862934683847831, yaw: -2.9286305307347504}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07787940371038093
        size_b: 0.09598569647418989
        thickness: 0.01948524455885972
        pose: {x: 0.07652448670790238, y: -0.04107202405755578, yaw: 2.46434917244238}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04350022517613972
        size_b: 0.04637445629364902
        thickness: 0.014440414204077934
        pose: {x: -0.10743483918011175, y: 0.1031643911030737, yaw: -1.3062154849444274}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07250377304640299
        size_b: 0.0835422398121746
        thickness: 0.01522034132966369
        pose: {x: 0.025831473255767096, y: 0.029281492527568537, yaw: -2.498216610768814}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04845491260183002
        size_b: 0.06409648825449182
        thickness: 0.011673572155993307
        pose: {x: 0.017625456665817107, y: 0.10246786574786518, yaw: 0.9970720864547573}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0991082993830369
        size_b: 0.08539352083657814
        thickness: 0.01776613655814242
        pose: {x: 0.142854638587113, y: 0.025892071420540896, yaw: -0.420578930212399}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05212066642435331
        size_b: 0.09611007276460534
        thickness: 0.010511690570240683
        pose: {x: -0.04650925081116179, y: 0.020375018765525006, yaw: 1.5687506888407068}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05078866217899136
        size_b: 0.06651625516268916
        thickness: 0.01921285529836586
        pose: {x: -0.12328367743953098, y: 0.034501516577576885, yaw: 2.3874561895231485}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07467338706014365
        size_b: 0.05477925360645533
        thickness: 0.013190556477020873
        pose: {x: 0.02154023461292754, y: 0.04879784399486962, yaw: -0.643971925614407}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04129485008676658
        size_b: 0.09469127031592359
        thickness: 0.017677742341507693
        pose: {x: -0.11705327394750033, y: 0.05567690641797406, yaw: 2.9026879072526333}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.045127861359713424
        size_b: 0.045558386808865654
        thickness: 0.013966514764561734
        pose: {x: 0.09268493903237546, y: -0.0837801295150015, yaw: -0.4506483026970711}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08660762584059276
        size_b: 0.07714989200079461
        thickness: 0.01434576033357655
        pose: {x: -0.04965767082531377, y: -0.06120745844506822, yaw: -1.2733943013691968}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0525873814816724
        size_b: 0.047817965627876755
        thickness: 0.01837550020375975
        pose: {x: -0.1177133723487057, y: -0.05302219454401748, yaw: -1.069249351479992}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08108005765839514
        size_b: 0.06492316538338791
        thickness: 0.014039511614719703
        pose: {x: 0.02014421370592251, y: -0.08072882247678886, yaw: 0.8792590053047995}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04464118611898399
        size_b: 0.06555183073774573
        thickness: 0.01638769771697213
        pose: {x: 0.14300878999315964, y: -0.11345841926130698, yaw: 1.9639333201929432}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0703303173046578
        size_b: 0.0575103042414951
        thickness: 0.01192417966254098
        pose: {x: -0.04925484049084783, y: 0.04665476494856874, yaw: 2.8641844681994337}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04785950152827511
        size_b: 0.059869963537548296
        thickness: 0.016184899882862886
        pose: {x: -0.05594884926935942, y: 0.11377431622224395, yaw: -1.098375759193257}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06653492193007378
        size_b: 0.07071904862667525
        thickness: 0.010458730215706164
        pose: {x: 0.11788170593347845, y: 0.04928212198018861, yaw: 0.40243352501254215}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06619411555670025
        size_b: 0.07485321616644283
        thickness: 0.010775849800267929
        pose: {x: -0.04130240632192403, y: -0.0892803304777379, yaw: 2.14974866342839}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040289390928641554
        size_b: 0.07989767599350525
        thickness: 0.014661119450699794
        pose: {x: 0.08936021506031158, y: -0.11499851588915498, yaw: 0.0048047682855894}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06752213796577534
        size_b: 0.08716622653826633
        thickness: 0.011642017201055678
        pose: {x: -0.029198663642203027, y: 0.005593413521372159, yaw: -2.0246311017031755}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07236343887356671
        size_b: 0.04692533246655971
        thickness: 0.018781040737548632
        pose: {x: 0.02791779090174877, y: 0.0923035752825943, yaw: 2.5102073115734136}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07648987805310253
        size_b: 0.05486985928517553
        thickness: 0.013154278812202583
        pose: {x: -0.11035691058301116, y: 0.019710550843997837, yaw: 0.06297190383623219}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.045788340243184344
        size_b: 0.08243057068472126
        thickness: 0.019645223124845155
        pose: {x: 0.12670328825119723, y: -0.0714449804265855, yaw: 0.4312212559630981}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046029605475498676
        size_b: 0.04345459422919662
        thickness: 0.012265218073148398
        pose: {x: 0.033031023023137596, y: 0.007694554088675143, yaw: 2.6438760373735564}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09278129689226514
        size_b: 0.07987497757395493
        thickness: 0.012333805266201947
        pose: {x: 0.1131053982237327, y: 0.0027409060369303065, yaw: -0.23254526950090204}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08782314688490961
        size_b: 0.07426466366012202
        thickness: 0.018505674666194374
        pose: {x: 0.09747828496925642, y: -0.05594521056578097, yaw: -2.81968351269191}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06864209277365194
        size_b: 0.09161739178960321
        thickness: 0.016637749002821424
        pose: {x: -0.014659197089093162, y: -0.05603257454638516, yaw: -0.9630067335469574}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07195637804643076
        size_b: 0.042171667359990804
        thickness: 0.010522657801608123
        pose: {x: -0.06515973621286043, y: 0.11527595610042138, yaw: -0.09812163005446806}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04391313189559538
        size_b: 0.0829638112305833
        thickness: 0.011505412920780108
        pose: {x: -0.12973656616574508, y: 0.028439826275590246, yaw: -0.8417552714668521}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.052959532895225134
        size_b: 0.06508761439309331
        thickness: 0.013904105952257537
        pose: {x: -0.0749958571407988, y: 0.0550132654180715, yaw: -2.6758032207954607}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.044209999824573354
        size_b: 0.07638157838764761
        thickness: 0.01518978853817822
        pose: {x: 0.04361185871124962, y: 0.06435229253260402, yaw: 2.2340991109475024}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08233600494385697
        size_b: 0.04275374739110566
        thickness: 0.010528955815193645
        pose: {x: -0.13680397998762814, y: 0.10474668336114931, yaw: -2.1022502161350523}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.056363337422449034
        size_b: 0.04968111149947348
        thickness: 0.014662810672955258
        pose: {x: 0.14176063685790033, y: -0.004970414388599023, yaw: -1.068819283394304}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0595405162594191
        size_b: 0.05217592479997441
        thickness: 0.017683108538696073
        pose: {x: -0.12530054248684885, y: 0.026758122821699093, yaw: -0.304976231902379}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04208156158377796
        size_b: 0.051052824851313454
        thickness: 0.015483326187629449
        pose: {x: 0.03672321267356402, y: 0.07678288995378707, yaw: -1.482694434676329}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09233859120904127
        size_b: 0.09131544651370363
        thickness: 0.010541811206450296
        pose: {x: 0.06736886271737508, y: -0.004241952260419596, yaw: -2.601038618847359}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05294885738593354
        size_b: 0.05568580331847717
        thickness: 0.01807155936991883
        pose: {x: -0.07923396219156105, y: -0.04951035488574285, yaw: 1.1109692331419279}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09606802423616259
        size_b: 0.09127218162033736
        thickness: 0.016964512772402726
        pose: {x: -0.015057677053574248, y: -0.0605829609638973, yaw: -0.2746442396294033}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04843167408658328
        size_b: 0.07197370022250946
        thickness: 0.0194277057731519
        pose: {x: -0.08987574980697571, y: 0.08204528579748457, yaw: 3.0602273763057948}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07563974424868822
        size_b: 0.08178109835457589
        thickness: 0.010055156864781893
        pose: {x: -0.07211787212393803, y: 0.00012374450305366325, yaw: -1.2887062389071675}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06680780561079837
        size_b: 0.04098142470710079
        thickness: 0.018473648259657888
        pose: {x: 0.058863387260578465, y: 0.0004658082932403884, yaw: -2.805871431873503}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04488674478373523
        size_b: 0.04861931952953928
        thickness: 0.016169066901765793
        pose: {x: 0.09434278686913594, y: -0.059027568938324046, yaw: 0.17581213493525816}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0897214549702677
        size_b: 0.09895735832195615
        thickness: 0.013115387539636106
        pose: {x: -0.0029999410288589386, y: 0.060987508986163085, yaw: 2.827724234707361}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04098773909884468
        size_b: 0.0909604957804025
        thickness: 0.010784360670421753
        pose: {x: -0.11019833749082933, y: 0.026766901772105466, yaw: 1.9934704502647023}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06442325933785906
        size_b: 0.04783085819841363
        thickness: 0.0191034681458062
        pose: {x: -0.05220121370292813, y: 0.002360632375112859, yaw: -2.73880452954169}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08429750873412453
        size_b: 0.04421517843333709
        thickness: 0.012395693470571414
        pose: {x: 0.0898504822719069, y: -0.06675461812645445, yaw: 1.2879981078844285}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07981932213154272
        size_b: 0.0445918731895405
        thickness: 0.014808766180767477
        pose: {x: 0.01883124883918008, y: -0.084907929843789, yaw: 1.681140587045923}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.043939790127978426
        size_b: 0.05484670164385356
        thickness: 0.014556952496122523
        pose: {x: -0.12138557654342044, y: -0.05549433988450993, yaw: 2.6347183444172257}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07826729768848566
        size_b: 0.06127222800043437
        thickness: 0.018599852039605198
        pose: {x: 0.03151747269217478, y: 0.06820183448007913, yaw: 1.1584783540224821}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04599827051021101
        size_b: 0.04335771348450214
        thickness: 0.01034945705661388
        pose: {x: 0.08313061363301988, y: -0.003372422207029078, yaw: -2.2376367711369567}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05742737493031608
        size_b: 0.09904530510241175
        thickness: 0.015715232433275248
        pose: {x: 0.016375803473809097, y: 0.044860305383618806, yaw: 2.7420909227168906}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05219427392408682
        size_b: 0.045627330943791185
        thickness: 0.012109392445599025
        pose: {x: -0.04169110145473409, y: 0.039693238330666625, yaw: 2.8226987675427697}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08218760543932954
        size_b: 0.046120824802883806
        thickness: 0.013435174483146234
        pose: {x: -0.14021354871668132, y: 0.10349274445802345, yaw: 0.5136256816567193}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05260269525766372
        size_b: 0.08671602889990479
        thickness: 0.011605384682084594
        pose: {x: -0.041803188681843136, y: 0.1106032574513925, yaw: 1.379726867835136}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06542005681392142
        size_b: 0.06471010346754513
        thickness: 0.017344581016176662
        pose: {x: -0.12532441498130717, y: 0.017940745453759843, yaw: 2.380014312463177}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08090167376484585
        size_b: 0.08582006973129472
        thickness: 0.019540302243450124
        pose: {x: -0.1285869783861778, y: -0.08503605054188004, yaw: 2.4443413186819374}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08207469050219582
        size_b: 0.08258827038579922
        thickness: 0.011901137180411681
        pose: {x: -0.027593810995632975, y: -0.09012443649449853, yaw: -2.2571194660768983}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07564388882239925
        size_b: 0.06114125321047481
        thickness: 0.015919030942592557
        pose: {x: -0.11305869924742651, y: 0.036330597930693105, yaw: -0.5009619910541798}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.061342850688940326
        size_b: 0.09459481123488175
        thickness: 0.016516829618825474
        pose: {x: 0.11550727105503188, y: -0.03048174955482525, yaw: -0.6266970380372592}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08354061164814011
        size_b: 0.06352327890906935
        thickness: 0.011016214651690477
        pose: {x: 0.016354939157451037, y: -0.01571507994328636, yaw: -0.026263328767754057}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0699698730114803
        size_b: 0.08010312787530297
        thickness: 0.017868501056031244
        pose: {x: -0.003324389878235412, y: 0.08331822496836387, yaw: -2.859009798366266}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08745491334377609
        size_b: 0.08586983050870785
        thickness: 0.01986297246799448
        pose: {x: 0.05010007308486919, y: -0.09073224088518184, yaw: -2.4261549027492753}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0942638694920121
        size_b: 0.07614211203674537
        thickness: 0.015958204701409708
        pose: {x: -0.05568264614542836, y: -0.08559519874787834, yaw: 1.804835741752421}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04994167050717552
        size_b: 0.0609469099772074
        thickness: 0.010166718055103208
        pose: {x: -0.1351228623467733, y: 0.08647978521225311, yaw: -2.726542041917725}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.057469676069459893
        size_b: 0.06375570158098656
        thickness: 0.015217438237862254
        pose: {x: -0.14328082669712006, y: -0.07920133670868991, yaw: -0.8064132531040475}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08014669892657866
        size_b: 0.046125539759228916
        thickness: 0.01361559920920367
        pose: {x: 0.02743627323652463, y: 0.04429445051509449, yaw: -0.5203287349898091}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08637604559159387
        size_b: 0.07676375463855706
        thickness: 0.01046347547652377
        pose: {x: 0.1381718677478998, y: -0.08707242946519907, yaw: -2.265047082316834}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07728312849607366
        size_b: 0.05308826766388296
        thickness: 0.017668753697042613
        pose: {x: -0.04028547034103268, y: -0.017040710610606497, yaw: 2.1847406260294076}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09022787801208705
        size_b: 0.08977096780005431
        thickness: 0.01698923393710539
        pose: {x: -0.14296403349784134, y: 0.003768696228861196, yaw: -1.5003844747374906}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.050911699009042605
        size_b: 0.047530790919607935
        thickness: 0.01812476314123991
        pose: {x: -0.13043109326655244, y: 0.08685176283189977, yaw: 3.000664048889469}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09378081141232125
        size_b: 0.05962410778418898
        thickness: 0.019235601611099586
        pose: {x: 0.13677976598846076, y: -0.06647646861616234, yaw: -0.89779855996498}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08793480563505424
        size_b: 0.060432065299280344
        thickness: 0.014375976200679095
        pose: {x: 0.046491216594512476, y: 0.0684725809149464, yaw: -1.3882466475536488}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09306827485710487
        size_b: 0.042520683448552574
        thickness: 0.010791107339799474
        pose: {x: 0.04280234027344901, y: -0.05049279853531026, yaw: 1.147158859067689}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07003712837610855
        size_b: 0.06861213539495045
        thickness: 0.015962087126250534
        pose: {x: -0.024005718187873802, y: -0.10002749288721094, yaw: 1.2805509678500675}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07471135644571904
        size_b: 0.09300170553113117
        thickness: 0.01557711377681471
        pose: {x: 0.0968930838960715, y: 0.012313812503633347, yaw: 1.510463982320985}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050729113213140525
        size_b: 0.044182122239467395
        thickness: 0.01706628788773111
        pose: {x: 0.15675674837958148, y: -0.07058528534703264, yaw: -2.987960632941721}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.061925757846983856
        size_b: 0.045004049985909005
        thickness: 0.016804725620137677
        pose: {x: -0.1459808366147875, y: -9.526748425905604e-05, yaw: 2.977173886911224}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.090614208450369
        size_b: 0.06559310731193167
        thickness: 0.018141208952932426
        pose: {x: -0.12234370649949282, y: -0.09073378394295392, yaw: -2.761429758609808}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09264802829770044
        size_b: 0.07947533637417803
        thickness: 0.010015002215703174
        pose: {x: 0.08494478981131368, y: -0.06619377379415435, yaw: -2.924647628837429}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09072101993287421
        size_b: 0.06364526085166916
        thickness: 0.014735751224267069
        pose: {x: -0.020974807590952736, y: 0.07174261982916343, yaw: -2.786253414251807}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.061698123599602875
        size_b: 0.06531476263145589
        thickness: 0.01743372224291178
        pose: {x: -0.11955846666749269, y: 0.07413028909113206, yaw: -0.7740740319641559}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07228924945175969
        size_b: 0.09404756589406424
        thickness: 0.01962094521714553
        pose: {x: -0.14017015722492077, y: -0.013298657371151573, yaw: -1.6231267200304174}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08364679374037856
        size_b: 0.06927958369460695
        thickness: 0.01464499442899888
        pose: {x: 0.12707976257960168, y: -0.012406822006358186, yaw: -0.4661981221126359}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04052659783335067
        size_b: 0.08559773303643611
        thickness: 0.01143925220498667
        pose: {x: 0.1610386947765929, y: -0.06326125520095507, yaw: 1.9720692355354865}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07252240774593946
        size_b: 0.0901053817891984
        thickness: 0.01293548408937607
        pose: {x: -0.011313289773284219, y: -0.014646793981903938, yaw: -0.58160925333662}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.051853892878450505
        size_b: 0.08236827923782555
        thickness: 0.011025477625896608
        pose: {x: 0.05431642252049713, y: 0.10359302807037489, yaw: 2.008584038630504}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07944645831360014
        size_b: 0.0822721675034011
        thickness: 0.012609811436717314
        pose: {x: 0.05632135728058138, y: 0.02966265205050786, yaw: -0.9163584290888984}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05455303206089496
        size_b: 0.07590825313800467
        thickness: 0.013636399079660202
        pose: {x: 0.11045427837484381, y: -0.05287329314950406, yaw: -0.7105562884904613}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04930659710328315
        size_b: 0.06175328768374787
        thickness: 0.01663419736576633
        pose: {x: 0.04631839973087282, y: -0.05121027439144227, yaw: -0.03423729640187112}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04906330739373345
        size_b: 0.04336787484109763
        thickness: 0.011265830833952115
        pose: {x: 0.1351560491611612, y: 0.038213103112165435, yaw: -2.1218000141963764}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048309177531458934
        size_b: 0.07513490633780098
        thickness: 0.019360362165277187
        pose: {x: -0.11286873912063304, y: 0.10275593929176405, yaw: 2.6910666684584132}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06929390479114839
        size_b: 0.08491542306946631
        thickness: 0.01226847152412045
        pose: {x: -0.09514297768223637, y: 0.09088178580025769, yaw: -1.9806167349533101}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05995853572223463
        size_b: 0.07610040331101997
        thickness: 0.01193138140926222
        pose: {x: -0.0016994839109091137, y: 0.12124418081076996, yaw: 1.003987891908901}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07612858509753018
        size_b: 0.06919416555057296
        thickness: 0.019086600638378394
        pose: {x: 0.13423510358925958, y: 0.0017587908967534828, yaw: 2.883513901498353}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09044768028964664
        size_b: 0.059115955436860074
        thickness: 0.017650529375299928
        pose: {x: -0.01095457284513171, y: 0.003891410839597098, yaw: -1.851310087792367}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.057003315382467154
        size_b: 0.09228602284972545
        thickness: 0.01848011423634214
        pose: {x: 0.0533224755901707, y: 0.06287167314911743, yaw: -1.0319540966010314}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07482102857566975
        size_b: 0.060637387216514335
        thickness: 0.0182848712107117
        pose: {x: -0.09642607457578369, y: -0.00560664890172799, yaw: -2.236348711105849}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.055719689191169375
        size_b: 0.04010612903515174
        thickness: 0.01769424283859513
        pose: {x: -0.1121267116484937, y: -0.11004412610178958, yaw: 2.53195005453897}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07198611246103562
        size_b: 0.09155239854268651
        thickness: 0.011915964674659232
        pose: {x: -0.09411793579945806, y: 0.05177665102083741, yaw: 2.8889149120181132}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07041097010851732
        size_b: 0.05647788976559892
        thickness: 0.010764253121711111
        pose: {x: 0.13509025958742757, y: -0.03890474651380498, yaw: 1.447153243505042}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07210180602688518
        size_b: 0.05517045063961434
        thickness: 0.015279440660210065
        pose: {x: 0.05481585234172373, y: -0.05306157206421236, yaw: -2.145873673940946}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05680518547829966
        size_b: 0.04194876165484346
        thickness: 0.016242142020236796
        pose: {x: -0.08880914837222978, y: -0.041745597793581196, yaw: -2.40626432931435}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05983234552041465
        size_b: 0.0491707862401539
        thickness: 0.01838569327219689
        pose: {x: 0.06876941013373006, y: 0.043514451486407285, yaw: -2.6589443704327267}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.053751883783646356
        size_b: 0.042037285005066885
        thickness: 0.017559089616883333
        pose: {x: -0.02494341402560099, y: -0.01991982888974833, yaw: 1.5679266566613883}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08613321702750651
        size_b: 0.046444659618205805
        thickness: 0.015255820394265134
        pose: {x: -0.11366147001029707, y: -0.09553761315743156, yaw: 0.9026640129019645}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06195097098320977
        size_b: 0.06232797484006142
        thickness: 0.015017649434539232
        pose: {x: 0.14423593966740553, y: -0.008427794986452887, yaw: 0.5750341904032745}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06834005916997489
        size_b: 0.04600751213675591
        thickness: 0.015642350626442997
        pose: {x: 0.04925939438627121, y: 0.05259248777912641, yaw: 2.559714334159434}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0943460531439021
        size_b: 0.06993081246092075
        thickness: 0.010485299434832477
        pose: {x: -0.03248085700749842, y: 0.08623722273649864, yaw: -0.22935204418073907}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09116271619992841
        size_b: 0.04523413563458972
        thickness: 0.01350759217361832
        pose: {x: 0.057762144845593444, y: -0.015066634239223622, yaw: -2.797951661106423}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06600844513754262
        size_b: 0.04004813151334163
        thickness: 0.010412149196843102
        pose: {x: -0.07888152197748899, y: 0.0765769557759999, yaw: 0.9701865344683593}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04839478554863996
        size_b: 0.08723146103778617
        thickness: 0.013693062043266563
        pose: {x: -0.021546826714795964, y: 0.05920184204364609, yaw: -0.1415700907902071}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09479169276498874
        size_b: 0.09281165448725881
        thickness: 0.014006930420131252
        pose: {x: 0.05771597031312008, y: 0.058010760801693366, yaw: -3.0346488643073712}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07707333882094095
        size_b: 0.04603094134940583
        thickness: 0.017086168353992223
        pose: {x: -0.0780316798397476, y: -0.017335155644353437, yaw: 1.1399661101198824}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04446723152089384
        size_b: 0.052878196316668444
        thickness: 0.018993427436620948
        pose: {x: -0.020834325694174333, y: 0.11422833947899452, yaw: -1.68094654831998}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07548760593569377
        size_b: 0.09953515075648292
        thickness: 0.019087416782896688
        pose: {x: 0.11399259482136176, y: -0.014157819872677713, yaw: -2.1158383362634705}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09447636784054851
        size_b: 0.04606285811522633
        thickness: 0.017274649998838335
        pose: {x: 0.05759258245696727, y: -0.03502307990732252, yaw: 0.349997911566446}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.055004254066884056
        size_b: 0.04984409521367612
        thickness: 0.012037006244200349
        pose: {x: -0.02815533756027966, y: 0.04187702880892352, yaw: -1.5310899081464877}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07304423052135528
        size_b: 0.054213535875510824
        thickness: 0.012326858529575328
        pose: {x: 0.1374154708724424, y: -0.05026810417066062, yaw: -1.5993321983807185}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.059630696701748906
        size_b: 0.04665943716167805
        thickness: 0.01598032673665733
        pose: {x: -0.1469414366400146, y: -0.04836288818280886, yaw: -1.6901492331735573}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04417152727536593
        size_b: 0.07071872924314558
        thickness: 0.015323696085337967
        pose: {x: 0.06550448877705786, y: 0.07650767554689669, yaw: 2.2666435686836373}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0404232094957392
        size_b: 0.056005425825586055
        thickness: 0.018849414310495624
        pose: {x: -0.028459312895153403, y: 0.11279420396392928, yaw: -2.1765818874449048}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.049652884074780385
        size_b: 0.06821455426833382
        thickness: 0.019930038359453506
        pose: {x: 0.002053924290880641, y: 0.0894765077475939, yaw: 0.5150713315047821}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06756515093563183
        size_b: 0.09262783170843639
        thickness: 0.01810031277431809
        pose: {x: -0.021849008335720815, y: -0.0221661890529712, yaw: 0.8751202733215377}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0490263235999857
        size_b: 0.06431355674495501
        thickness: 0.015843402118390037
        pose: {x: -0.058679482320966876, y: -0.10159720592531145, yaw: 1.4928671983686872}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04165194705868638
        size_b: 0.0556501104146084
        thickness: 0.01914794849904304
        pose: {x: -0.12386501000512307, y: -0.10458571310675618, yaw: 2.943665957649335}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04408762080494676
        size_b: 0.05196002596343748
        thickness: 0.013158770736854978
        pose: {x: 0.07393890356266103, y: -0.020749755118850285, yaw: 3.1228240720622518}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05864227592119463
        size_b: 0.09214016297286368
        thickness: 0.011315579917921974
        pose: {x: -0.12453882459022922, y: -0.041174033728014994, yaw: 2.4874891565384347}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09442187899503
        size_b: 0.042552650382378904
        thickness: 0.01816937484901559
        pose: {x: 0.010985294380958258, y: 0.04303601054299319, yaw: -2.3697533078380943}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05764102406547682
        size_b: 0.08828052689644286
        thickness: 0.017484046100627232
        pose: {x: 0.005143298965564952, y: -0.03362718470129454, yaw: 1.7272269156179325}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09636416499471623
        size_b: 0.04345937197139874
        thickness: 0.016832072607223338
        pose: {x: 0.08958949347439661, y: -0.033441540022933446, yaw: 0.7415667799895451}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.053996334183526104
        size_b: 0.04146948144331819
        thickness: 0.017360604397672414
        pose: {x: -0.14645251609160526, y: -0.09460723585736164, yaw: 2.318621145554509}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08009569994948751
        size_b: 0.06528722925127098
        thickness: 0.01619780070675561
        pose: {x: -0.0783168734828202, y: -0.011429334431191845, yaw: 1.9523299814438344}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0606031031901557
        size_b: 0.041536828887933926
        thickness: 0.01958855676008872
        pose: {x: -0.08464600816131636, y: 0.07578090147305663, yaw: 3.010590343441195}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0452185234561193
        size_b: 0.0786255669530437
        thickness: 0.019846559250419917
        pose: {x: -0.09254979829744808, y: 0.10908383653429622, yaw: 0.7938220690854494}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045893832329960034
        size_b: 0.07783682249518264
        thickness: 0.017923441440814515
        pose: {x: -0.10295241119909027, y: 0.03777929174515646, yaw: 0.450142043072038}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06813013944307279
        size_b: 0.07245490700599638
        thickness: 0.018596664096336955
        pose: {x: -0.012811484111586974, y: -0.06341013645255869, yaw: 0.41780360650693726}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08916575250675259
        size_b: 0.05999842829708192
        thickness: 0.014180437986952166
        pose: {x: 0.0931926497010887, y: 0.043949413077718144, yaw: -1.3473369424611021}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07916755166298345
        size_b: 0.0962941576074525
        thickness: 0.013718896384962377
        pose: {x: 0.1011505316664628, y: -0.05588029071117797, yaw: -1.1176283753987764}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04948964348874706
        size_b: 0.05646388637584866
        thickness: 0.016438689792006092
        pose: {x: -0.01935624664530775, y: 0.09622729936331884, yaw: 2.7167397808340388}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09843328211155832
        size_b: 0.08874701471119892
        thickness: 0.011264806287930824
        pose: {x: -0.10424978526654466, y: -0.07767559244159158, yaw: 1.0523874878226414}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04980776080948343
        size_b: 0.043530471606496084
        thickness: 0.011842582562047893
        pose: {x: -0.08351153088008094, y: -0.014560214220182197, yaw: -2.9105468554243292}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.045253503826690154
        size_b: 0.06309191999680783
        thickness: 0.019103560465008988
        pose: {x: 0.06946035912901984, y: 0.10195441961357755, yaw: -0.9058360665404654}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0837358611263436
        size_b: 0.09713306384119078
        thickness: 0.019049314657815022
        pose: {x: 0.06618252346880801, y: -0.016991898873244496, yaw: -0.3318006086330101}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06885025270395473
        size_b: 0.08959423235177733
        thickness: 0.011163863210055585
        pose: {x: 0.15536260584120265, y: 0.0007033816993101275, yaw: -0.5567160281043386}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04441386633986342
        size_b: 0.05312819706969146
        thickness: 0.015687662116430596
        pose: {x: 0.05408148758650315, y: -0.0861394780834956, yaw: 2.7783051447098304}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08897501885535222
        size_b: 0.07436092549353106
        thickness: 0.01934736764303977
        pose: {x: 0.09307107242053009, y: -0.033280333884617944, yaw: 2.733065860557585}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.059913123340591457
        size_b: 0.040870499137110154
        thickness: 0.014072218187130617
        pose: {x: 0.019454872615882662, y: -0.022808280602063025, yaw: 1.030059009171457}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07621760975070213
        size_b: 0.0702419401097705
        thickness: 0.019064808663700097
        pose: {x: 0.0230087638908145, y: 0.08130919799781251, yaw: 1.0005149446141157}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05350046416395175
        size_b: 0.08000425372938441
        thickness: 0.011384243463855496
        pose: {x: -0.07620881692553814, y: 0.072558083572824, yaw: 1.7632073415056855}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05982508757675772
        size_b: 0.09799134278791752
        thickness: 0.010330864164770559
        pose: {x: 0.15412963899103846, y: 0.07379530957843503, yaw: -0.5793475635151362}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09449255444307568
        size_b: 0.0625952707272156
        thickness: 0.01228413268319891
        pose: {x: -0.09511734159380644, y: -0.022651928540494512, yaw: -0.8359273143326234}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05061167470392612
        size_b: 0.04244250827512734
        thickness: 0.01122014671105398
        pose: {x: 0.023548859230926956, y: 0.11641434002960356, yaw: 1.1563440880770468}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07674650125903304
        size_b: 0.063454428315624
        thickness: 0.011228454178719621
        pose: {x: -0.05446017315699289, y: 0.052185318262400984, yaw: 0.9755593768450375}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04334828071958874
        size_b: 0.0421949192184789
        thickness: 0.012235259620755315
        pose: {x: -0.057662123464970474, y: -0.09150172129140022, yaw: -0.5390765533531656}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07951313269634713
        size_b: 0.05108936633896791
        thickness: 0.012820406011226962
        pose: {x: 0.03589315334984104, y: -0.09783290280963261, yaw: -2.245821865246625}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.072428971788138
        size_b: 0.09462202821295021
        thickness: 0.01582507591802294
        pose: {x: 0.13726353295652197, y: 0.034806042852601686, yaw: -0.6317815577197794}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05395328863122836
        size_b: 0.04743228213539545
        thickness: 0.018145614865376233
        pose: {x: 0.03601506573520269, y: 0.035960213323655454, yaw: 1.3737205417829985}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.043726631474892926
        size_b: 0.04541591458275707
        thickness: 0.010584878098029531
        pose: {x: -0.028559598261443327, y: 0.08006791062151652, yaw: -2.5727058479154254}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04020108149856363
        size_b: 0.053544623273414374
        thickness: 0.011189050452648707
        pose: {x: 0.049731896083004684, y: 0.023001482989259886, yaw: 0.6054392747343367}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08058514876385994
        size_b: 0.08441777457163549
        thickness: 0.010499178073654018
        pose: {x: 0.0011867893579141642, y: -0.076940879314568, yaw: -2.6295032315895464}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06539625349039564
        size_b: 0.08782331713938692
        thickness: 0.010920230045917861
        pose: {x: 0.11793812965308412, y: -0.0852810747514036, yaw: 1.9261519812140193}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09252484296389712
        size_b: 0.055136388709116246
        thickness: 0.013852424039716631
        pose: {x: -0.1093444844614504, y: 0.08861813583087003, yaw: -2.1595803559636013}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07643938564982383
        size_b: 0.06730623636932218
        thickness: 0.017448584736957862
        pose: {x: -0.04671158735701478, y: 0.0025342089304140614, yaw: -1.7633745553192381}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09396728184299125
        size_b: 0.06200104562164396
        thickness: 0.013384329347158223
        pose: {x: 0.03616745752541689, y: 0.027926648477294563, yaw: -0.7673108801402009}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07088545658020126
        size_b: 0.08833541037987652
        thickness: 0.010898699067508554
        pose: {x: -0.01001023219798075, y: -0.04221421285521462, yaw: -2.848201895276574}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08498817814779075
        size_b: 0.0779692475566274
        thickness: 0.014412760564718826
        pose: {x: 0.14513616842616672, y: 0.006066965598083882, yaw: -0.37061548766516017}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04284663380517724
        size_b: 0.04709810029722425
        thickness: 0.016928714767738398
        pose: {x: -0.06912547185882424, y: -0.0027651828075758167, yaw: 2.7088357697140237}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08246058127408629
        size_b: 0.06283330103223281
        thickness: 0.01112322864949822
        pose: {x: -0.11264475389020893, y: 0.06238126045124012, yaw: -1.947405434385632}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06368458343963022
        size_b: 0.04148733584401608
        thickness: 0.015351964952357286
        pose: {x: 0.03874696014357061, y: 0.11717033740766605, yaw: -2.8882474545064065}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04908064367135416
        size_b: 0.0649934762061117
        thickness: 0.019510818506885505
        pose: {x: 0.041653386406149406, y: -0.05429138246959145, yaw: -0.36212435066998605}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.076284616675412
        size_b: 0.08179748745804531
        thickness: 0.018057769900064094
        pose: {x: -0.07841339777754411, y: 0.027897455179637154, yaw: -0.6195368286293403}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09958309812544457
        size_b: 0.06389684097056686
        thickness: 0.010819526566240117
        pose: {x: 0.07966709654306811, y: 0.041553679030167594, yaw: 0.5737409477235489}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04188728731541239
        size_b: 0.08738115570450664
        thickness: 0.013887178876738161
        pose: {x: 0.08898749704210693, y: -0.08224034604030994, yaw: 2.0266894997693736}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07804913214607395
        size_b: 0.04935873081328025
        thickness: 0.016726491592348795
        pose: {x: -0.08603715500198279, y: 0.10366562545171655, yaw: -0.08000717750953923}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.060145658805689395
        size_b: 0.0594729426670739
        thickness: 0.013175923244746444
        pose: {x: -0.03192825332828797, y: -0.08293449209222714, yaw: -1.9110790919322551}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07631550647885715
        size_b: 0.06749501451170423
        thickness: 0.012025882513149438
        pose: {x: 0.02908918320973046, y: 0.10194059700624317, yaw: 2.934959239607287}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06283530788931173
        size_b: 0.060789521178993416
        thickness: 0.011522277304269982
        pose: {x: 0.14256656826063258, y: -0.020888809038212258, yaw: 2.8180874167796306}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06335770507527204
        size_b: 0.09672762740459465
        thickness: 0.012102234421749717
        pose: {x: 0.10196668263870202, y: 0.09414993618290894, yaw: -2.5814970204986913}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09094850948022758
        size_b: 0.05580793430203098
        thickness: 0.012155503557898096
        pose: {x: 0.03450256965319906, y: -0.015017827957840221, yaw: 1.7119953492224376}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05885103144428666
        size_b: 0.04578362130435911
        thickness: 0.011237343972545031
        pose: {x: 0.0944890160043905, y: -0.003841714804817209, yaw: -0.6397810087656555}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.051879791125150634
        size_b: 0.09974322800024978
        thickness: 0.015756621772851476
        pose: {x: -0.05069657497064872, y: 0.07877424908425068, yaw: 1.681400338096533}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07007050218271371
        size_b: 0.056462841024945906
        thickness: 0.015344803727990845
        pose: {x: -0.054578136693119395, y: 0.037371000332382, yaw: 2.744826366396053}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05392807378879331
        size_b: 0.062086672116870925
        thickness: 0.01033089147963954
        pose: {x: 0.10035627736630064, y: 0.045193975119943906, yaw: 2.4098874366109113}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04831931688255818
        size_b: 0.08061644013124614
        thickness: 0.010270923888930576
        pose: {x: 0.1511752056255545, y: -0.06878381134560077, yaw: -0.5670801527344733}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.057052481115575954
        size_b: 0.0415132190368106
        thickness: 0.011202633556253807
        pose: {x: -0.06310322298526225, y: 0.09398796227530418, yaw: -2.1926387804696343}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08340612793824001
        size_b: 0.04911649553876053
        thickness: 0.013152549612327515
        pose: {x: 0.08223695289832281, y: -0.05441337384863548, yaw: 2.003913157403277}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05329238983937853
        size_b: 0.08100414854712215
        thickness: 0.016735443315247147
        pose: {x: -0.05279556404663055, y: -0.03459941780876495, yaw: -0.8911575666912692}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05277231927642111
        size_b: 0.05013783361872595
        thickness: 0.014266525614314952
        pose: {x: -0.10593759307287419, y: 0.09123316798495944, yaw: -2.643420402908227}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04028243326646476
        size_b: 0.05127202888425855
        thickness: 0.0178181492630165
        pose: {x: 0.14164740524480854, y: -0.07206629335212554, yaw: -0.17656404009772597}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.045548230751335454
        size_b: 0.07526660818878853
        thickness: 0.017076865218016067
        pose: {x: 0.022652582427232577, y: 0.10479676956170224, yaw: -1.7371781749630322}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08380028939032155
        size_b: 0.058290574209691304
        thickness: 0.019954012785268295
        pose: {x: 0.028728923102744358, y: 0.0390380390510264, yaw: 2.7728430720298416}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.095177622923311
        size_b: 0.07199476944325088
        thickness: 0.012403775538843524
        pose: {x: -0.08030668028792244, y: 0.004689851057825434, yaw: -2.184317973023633}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07255820524993359
        size_b: 0.09770946425504268
        thickness: 0.019237281319227872
        pose: {x: 0.12732204230101102, y: 0.0023974130378411427, yaw: 1.4075632662143889}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04406776255409534
        size_b: 0.09945076826701281
        thickness: 0.015624161597260548
        pose: {x: 0.015949355117779118, y: -0.06029247571445448, yaw: -1.2205314693605351}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06217525284484027
        size_b: 0.07723710846830997
        thickness: 0.011248897880910148
        pose: {x: 0.05400030660266087, y: 0.09787180121740185, yaw: -1.7462626867025557}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08304103554574069
        size_b: 0.0542962492394404
        thickness: 0.018284762181602944
        pose: {x: 0.04597008057190288, y: 0.02147875544772271, yaw: 2.8128939592095117}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04547186579379652
        size_b: 0.05256062870263527
        thickness: 0.013776172799102869
        pose: {x: -0.14255549366926012, y: -0.10625233563830581, yaw: 0.36672431263077243}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.058045574507990666
        size_b: 0.0817118861015749
        thickness: 0.012611135841498181
        pose: {x: 0.126441332881536, y: -0.06609062326588061, yaw: 2.7951854670791274}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047419288805017855
        size_b: 0.07668433173527844
        thickness: 0.018221361361414473
        pose: {x: 0.12727775675428923, y: 0.002778899835460317, yaw: 1.8448313241033372}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07052517873317529
        size_b: 0.0821425321000385
        thickness: 0.01661364621302993
        pose: {x: -0.1327609324633328, y: 0.0230705147363661, yaw: 2.7479143643053625}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0932673404088516
        size_b: 0.04550643792700141
        thickness: 0.014682458909176112
        pose: {x: 0.1490250879922751, y: -0.004906431462188665, yaw: -1.7248256954132877}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06073111412256217
        size_b: 0.09455668187551994
        thickness: 0.016958047966053567
        pose: {x: 0.09793689299161368, y: 0.05657137814115813, yaw: 0.6484243139975265}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05207848873276734
        size_b: 0.05239474308577811
        thickness: 0.011055961917629819
        pose: {x: 0.09541371750363017, y: -0.013356326286296433, yaw: 2.101944075287844}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07774762334342718
        size_b: 0.07514466418176563
        thickness: 0.016305734314144595
        pose: {x: 0.0210341117663859, y: -0.09580691554729977, yaw: -1.2670862206999258}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05369191512886958
        size_b: 0.05956806190856975
        thickness: 0.01054235655993501
        pose: {x: -0.1440926619594432, y: -0.09566900640771688, yaw: 2.4845427035370884}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06054491879659811
        size_b: 0.08026593074135942
        thickness: 0.016860154706019148
        pose: {x: 0.030342420789659288, y: 0.05173986564332442, yaw: 2.061946698957118}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050888333360534464
        size_b: 0.08276105488668056
        thickness: 0.01593216639522701
        pose: {x: 0.09555622738738695, y: -0.0017773452445553617, yaw: -1.5215692287037261}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06235985700788045
        size_b: 0.09727129416892587
        thickness: 0.011159966476409572
        pose: {x: -0.06105497409454273, y: -0.0179027588142652, yaw: 1.0897917922859355}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.069143682260654
        size_b: 0.06532554723294744
        thickness: 0.016746043079126527
        pose: {x: 0.02879023499489264, y: -0.04018148186849835, yaw: 1.9669656078794997}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06711495806327553
        size_b: 0.07929954708001923
        thickness: 0.01903792816605389
        pose: {x: -0.07073858845996561, y: 0.09523345817098997, yaw: 2.7214689406974024}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04890331776715878
        size_b: 0.05161339297750303
        thickness: 0.011261691144522492
        pose: {x: 0.13898198826142602, y: -0.08963434953650548, yaw: -2.1049028851541887}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05289327367157737
        size_b: 0.07563627398920769
        thickness: 0.012936100862588637
        pose: {x: 0.1544692465898455, y: -0.007769323303585929, yaw: 1.4795106235271298}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048802466669412216
        size_b: 0.07109859149863235
        thickness: 0.01101322282938029
        pose: {x: -0.03318267123627028, y: -0.10156364391708395, yaw: -1.2153224651797623}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05174367892881094
        size_b: 0.08811918963930751
        thickness: 0.01381278847681168
        pose: {x: 0.07371280020819534, y: -0.008587774370289902, yaw: -2.599942558211792}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08054738368544867
        size_b: 0.059109893178371425
        thickness: 0.018530293589709534
        pose: {x: 0.08605076644912862, y: 0.09376481566616579, yaw: -2.7984341418663607}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04688704021990436
        size_b: 0.06665714107540191
        thickness: 0.01591490239830895
        pose: {x: 0.05167962427149807, y: -0.1127059457929128, yaw: 0.7877043494194953}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0688489645965171
        size_b: 0.054807927347262246
        thickness: 0.015559558581146578
        pose: {x: -0.02427781095640978, y: -0.03380003738711946, yaw: 3.1141688360663373}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09638437394849841
        size_b: 0.09373166812982509
        thickness: 0.015498995919231377
        pose: {x: 0.14000790346735337, y: -0.02249815604401474, yaw: -2.4966706574485684}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06270871988759319
        size_b: 0.08110873712732992
        thickness: 0.014216414886162359
        pose: {x: 0.011894996096333613, y: 0.03427614537750918, yaw: 0.6653316829346094}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0543417994397524
        size_b: 0.06924227627628543
        thickness: 0.010154546847747983
        pose: {x: -0.1134301307562554, y: 0.1121324378635463, yaw: -2.8236711658309708}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05092294935958041
        size_b: 0.05013162960407851
        thickness: 0.010517995455382342
        pose: {x: 0.14145145179496102, y: 0.10433556807217292, yaw: -1.2265756921190973}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04876166915373109
        size_b: 0.09323964206122654
        thickness: 0.011458295699490877
        pose: {x: 0.028444405480404583, y: -0.03286394349865435, yaw: -0.7035541756109014}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07876513899937553
        size_b: 0.0699510886279306
        thickness: 0.019866890729946587
        pose: {x: -0.12606855241120235, y: 0.024243686835601852, yaw: 0.8301781444593597}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.054605361577693204
        size_b: 0.08702289201678709
        thickness: 0.01614010074679332
        pose: {x: -0.14259604332810527, y: -0.0028577731411812968, yaw: -2.2239750374110265}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07740201124420701
        size_b: 0.05648638840797496
        thickness: 0.017683898069186302
        pose: {x: -0.13419081585874565, y: 0.10168989058964083, yaw: -0.5187002959485829}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06957868501900244
        size_b: 0.07881657278866377
        thickness: 0.01159957594375306
        pose: {x: 0.03119393084257515, y: 0.09482146997063863, yaw: 2.983294620145741}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05414287132112981
        size_b: 0.08048082506873638
        thickness: 0.019541648645251042
        pose: {x: 0.1412094870594284, y: -0.03381063142190771, yaw: 0.009436720498725126}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08788960959189636
        size_b: 0.09111421217984972
        thickness: 0.01600842272259468
        pose: {x: -0.06766470330527355, y: 0.05016549155253347, yaw: -0.5694643342392238}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08887656440652744
        size_b: 0.0969024317590684
        thickness: 0.01763661230239552
        pose: {x: 0.05206969063542899, y: -0.03877380749782813, yaw: 1.6712319414409462}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07024108634446184
        size_b: 0.04368081931829764
        thickness: 0.01969740899864099
        pose: {x: 0.12835453682610515, y: 0.042513816479525554, yaw: -2.499227761396036}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08497436383456416
        size_b: 0.06029265077435786
        thickness: 0.018388730091129075
        pose: {x: 0.055169549487143144, y: -0.07385736064137022, yaw: 1.57612230686345}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0885435354356599
        size_b: 0.06880535816247543
        thickness: 0.0167506963345639
        pose: {x: 0.03639219761016331, y: 0.09340124753388909, yaw: -2.976731961895068}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.046709179443142776
        size_b: 0.04119044898234973
        thickness: 0.010285306955454888
        pose: {x: -0.12106572788350037, y: 0.10708038344980735, yaw: -3.0678031584590792}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08666631609172239
        size_b: 0.055785996485866865
        thickness: 0.015082176506835968
        pose: {x: -0.13015092553139873, y: 0.03158993011241801, yaw: 1.9207271674518527}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0682391241164127
        size_b: 0.052729479517496625
        thickness: 0.012117302259732635
        pose: {x: 0.049950100670065556, y: 0.0161628277044307, yaw: 3.011170501972173}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06657901583704717
        size_b: 0.0777691921306582
        thickness: 0.0194579926349916
        pose: {x: -0.009467515473970262, y: 0.10706403587987234, yaw: -3.1061620511455197}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042899173049947774
        size_b: 0.051372743925672426
        thickness: 0.01797324650832521
        pose: {x: -0.09546040918267835, y: -0.11442668297229402, yaw: -2.410657423301304}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0639647202366364
        size_b: 0.05328070468177523
        thickness: 0.013994949172760575
        pose: {x: -0.10317035419791468, y: -0.010189807839155001, yaw: -2.817677726825648}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04090128167179443
        size_b: 0.08375503348745969
        thickness: 0.019988823427385567
        pose: {x: -0.01759323407339361, y: 0.015845952307452588, yaw: -0.6844753808389199}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04115651544640129
        size_b: 0.0564265884431175
        thickness: 0.015400121064571552
        pose: {x: -0.02902840523786949, y: -0.10623265206380972, yaw: -1.6206173479266996}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08505548885234628
        size_b: 0.0506511964835275
        thickness: 0.013500353505667898
        pose: {x: 0.07893395447371054, y: 0.014715880982549874, yaw: -0.19239900448971836}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07146808942831112
        size_b: 0.07632286531283765
        thickness: 0.016723975960576145
        pose: {x: 0.04626937118935916, y: 0.07130707705031404, yaw: 1.480497335927062}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07693356775278824
        size_b: 0.05729232536056214
        thickness: 0.0144793283416694
        pose: {x: 0.1307512033215761, y: 0.019318707581055992, yaw: 2.2903291949632134}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07846586127203967
        size_b: 0.04390491017304348
        thickness: 0.01008603729407994
        pose: {x: 0.03477713603356167, y: 0.007223554124016596, yaw: -0.32100210955801867}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08513524125227195
        size_b: 0.0893941004823964
        thickness: 0.015986666493934473
        pose: {x: -0.03987253428394394, y: -0.08885111496228772, yaw: -0.2584624394098549}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08848425412646815
        size_b: 0.045913203733834194
        thickness: 0.019091408732606077
        pose: {x: -0.11645412757575074, y: -0.016304211462103146, yaw: 0.7371158452766124}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06347167853018795
        size_b: 0.08038058701439946
        thickness: 0.011745166352017182
        pose: {x: -0.10789935655942379, y: 0.0451261263448013, yaw: 0.3189883486468341}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08414030996616384
        size_b: 0.04392359438665073
        thickness: 0.019618991166904975
        pose: {x: 0.11814718431330273, y: -0.02325650206476247, yaw: 1.8203713416259975}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06716303018731257
        size_b: 0.08247910148079404
        thickness: 0.012366440153896912
        pose: {x: -0.05996925878445054, y: 0.09281330115722122, yaw: 0.7071697544525013}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.061755812388998875
        size_b: 0.046369969961912796
        thickness: 0.019055480191643312
        pose: {x: -0.058230311639284285, y: -0.03428515548350276, yaw: 2.6717767520684745}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05563346911886692
        size_b: 0.09376052746905855
        thickness: 0.013530077219303382
        pose: {x: 0.028843590805623525, y: 0.019016554104817042, yaw: -2.688068618567763}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07208711291248039
        size_b: 0.09659203623443482
        thickness: 0.017130085806324146
        pose: {x: 0.10559169293983975, y: -0.10022304233864604, yaw: 0.4084333059722942}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08108157343387618
        size_b: 0.046731257977673184
        thickness: 0.013036733573721287
        pose: {x: 0.037063666862686306, y: -0.10197305409684418, yaw: 1.524411879122514}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04001181536246322
        size_b: 0.0764899824717164
        thickness: 0.018590893767118637
        pose: {x: 0.010022077761678794, y: 0.04040615504117076, yaw: -2.639152808130005}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04606669617588221
        size_b: 0.07871940957860325
        thickness: 0.011905003976503414
        pose: {x: -0.1222478476272007, y: -0.06313152437744275, yaw: 3.0249417003324455}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0695495168246846
        size_b: 0.06071961780947907
        thickness: 0.014036693413672443
        pose: {x: -0.06194799027464071, y: 0.04274809153493542, yaw: -1.564350166575149}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0621369646943178
        size_b: 0.0892975501480957
        thickness: 0.01832752040211107
        pose: {x: -0.019005353711451567, y: -0.07772449100533348, yaw: 1.7754128429463067}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057399113531381434
        size_b: 0.07524770023624675
        thickness: 0.018832979727994532
        pose: {x: -0.12252329498091753, y: 0.087166274025639, yaw: 1.2172451496096617}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04495826810496869
        size_b: 0.062158974743780335
        thickness: 0.019549178855290245
        pose: {x: -0.07183482426372878, y: -0.03658996871955923, yaw: 2.7409051624015497}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09961742329537807
        size_b: 0.0844604622352607
        thickness: 0.018448554847801342
        pose: {x: -0.06112259615724808, y: -0.028742829674959267, yaw: 0.45968756258951426}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.046765835963524266
        size_b: 0.05073269504470401
        thickness: 0.01083984272811125
        pose: {x: -0.05915810673851381, y: 0.06786054213022213, yaw: -2.8290897701702713}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0490468009629378
        size_b: 0.04151096717748762
        thickness: 0.011838353485744257
        pose: {x: -0.025709568059947646, y: -0.1117563441042407, yaw: -2.8357514962113446}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07496730363840787
        size_b: 0.08115370746399905
        thickness: 0.013545221645998076
        pose: {x: 0.03881571653085093, y: -0.04254465287013081, yaw: -0.12742859231911652}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06232468813309938
        size_b: 0.05566203252810686
        thickness: 0.016685860553853737
        pose: {x: -0.14346672554653217, y: 0.02049700310712646, yaw: -0.47529928915150066}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04828081059586319
        size_b: 0.06551310774102592
        thickness: 0.012710570567983595
        pose: {x: -0.13490731349431673, y: 0.09751773556736583, yaw: -0.4718047265255536}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.048498680164776625
        size_b: 0.0554597770895408
        thickness: 0.01466990188402226
        pose: {x: 0.015080626143822572, y: 0.09244911618378394, yaw: 2.7103599702899093}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07126334422723812
        size_b: 0.04353331812612493
        thickness: 0.01289163753145071
        pose: {x: -0.027696893491714253, y: 0.03139623294166782, yaw: 2.7087624127804784}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09607361592415896
        size_b: 0.06974445177215868
        thickness: 0.016896439076766943
        pose: {x: 0.13201654540508528, y: -0.08329921368299112, yaw: -2.9220471950477687}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05100559208101535
        size_b: 0.07067774980103243
        thickness: 0.01588072586970882
        pose: {x: -0.1446756020272958, y: 0.00900936371466643, yaw: 1.6892825387708275}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07292381406012569
        size_b: 0.09067332469386241
        thickness: 0.019211606787549317
        pose: {x: 0.06860346160877029, y: 0.038102771226416476, yaw: -0.25034101729471336}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.087525823347542
        size_b: 0.09514008558054582
        thickness: 0.01815618995001882
        pose: {x: 0.030652012383536764, y: -0.06898101017543595, yaw: -1.6153903974005797}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0892897536453586
        size_b: 0.08982045415389413
        thickness: 0.017079289830765308
        pose: {x: -0.09305081860856346, y: 0.010542466776758241, yaw: -0.7010440065251817}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09717825928223224
        size_b: 0.09304618657820019
        thickness: 0.01570767943637358
        pose: {x: 0.11770407622465182, y: 0.04967951309209029, yaw: 0.8401221552873275}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04015332785962197
        size_b: 0.07479736546891472
        thickness: 0.016138041052559893
        pose: {x: 0.013835879797218212, y: 0.10802241629609584, yaw: -1.8374293375293602}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.079927175645156
        size_b: 0.04551096606928647
        thickness: 0.014902470282635947
        pose: {x: -0.1179164050006282, y: 0.09967079711937855, yaw: 2.9078218727447913}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05032428663679154
        size_b: 0.06833159562887306
        thickness: 0.015509577347974703
        pose: {x: -0.010306276005773524, y: 0.04887637419836868, yaw: -1.543651023271067}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08050215951436489
        size_b: 0.0413048766810908
        thickness: 0.01521954416771275
        pose: {x: 0.02076259847617097, y: -0.0006536030360226267, yaw: 0.34334544329227334}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08274877549181396
        size_b: 0.06512449114935713
        thickness: 0.01937028339735916
        pose: {x: -0.0766183320754146, y: 0.012012312291717314, yaw: 3.0423853441079878}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07107589987578745
        size_b: 0.05350018995587533
        thickness: 0.016604193442376326
        pose: {x: 0.052589071000638546, y: -0.008547569871252526, yaw: 1.628171016249655}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.041267874333520575
        size_b: 0.045484471079679324
        thickness: 0.015796940335443713
        pose: {x: -0.1137021731594253, y: -0.033961106534111954, yaw: 1.3766647958429363}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06401557200270099
        size_b: 0.04585875811454251
        thickness: 0.015970626009039757
        pose: {x: 0.09374678309795112, y: -0.0689160942427346, yaw: -0.9221976622343959}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.061483276419191484
        size_b: 0.05963752963818558
        thickness: 0.013297059753402063
        pose: {x: -0.0767259157396088, y: 0.08065694276808191, yaw: -0.6479127826398057}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046996161387000766
        size_b: 0.07882424277193631
        thickness: 0.01667668306521416
        pose: {x: 0.027268363244906668, y: 0.07226206323538634, yaw: -0.0029250939347820193}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07683550818480153
        size_b: 0.04355327302871289
        thickness: 0.016855767933124093
        pose: {x: -0.03279785658718816, y: 0.08908164943109542, yaw: -2.514289123187325}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07399712605069377
        size_b: 0.07254867460190101
        thickness: 0.011341171418056213
        pose: {x: -0.02381064109940828, y: 0.016858023322229493, yaw: -1.9096720940371743}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04482156794746648
        size_b: 0.06106135365580072
        thickness: 0.019595881715100957
        pose: {x: 0.04467264001658282, y: 0.07527042356978461, yaw: -2.679587234193759}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09311090512317233
        size_b: 0.08228295189461954
        thickness: 0.015284470179543874
        pose: {x: 0.05870907558695135, y: -0.07138359074549856, yaw: 2.1332371820949634}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04973602506548387
        size_b: 0.09146910827897449
        thickness: 0.014882207550648823
        pose: {x: 0.14556034143541238, y: -0.003106897775183859, yaw: 1.3573421909283505}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05186020966465658
        size_b: 0.08676845946640564
        thickness: 0.016541678397375033
        pose: {x: 0.13700264035590776, y: -0.0760696723496898, yaw: 0.45509513032590787}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04059568726136112
        size_b: 0.09376883494462179
        thickness: 0.012169952691620477
        pose: {x: 0.0039390310649715515, y: -0.026120751435448036, yaw: -1.2861534190662873}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08403036280882549
        size_b: 0.06179226845442215
        thickness: 0.016226993910090637
        pose: {x: -0.010429420105575904, y: -0.08538585572889998, yaw: -1.9979862816495848}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06615028220180755
        size_b: 0.06481927541388846
        thickness: 0.01900741813866708
        pose: {x: -0.12120053873403719, y: 0.05581249753107814, yaw: -2.8492839723651806}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08495682253766532
        size_b: 0.054013596579017234
        thickness: 0.01945045105698605
        pose: {x: 0.11998834407594468, y: -0.09077337099508867, yaw: 0.2185629926554653}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04956557130329522
        size_b: 0.09659910051196854
        thickness: 0.017940112817288772
        pose: {x: -0.11168801129452202, y: 0.11542816563465985, yaw: 2.674641581671442}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09441457350850543
        size_b: 0.0643108225376074
        thickness: 0.017774509455526166
        pose: {x: 0.04083369505673714, y: 0.039561681010512634, yaw: -1.0021878112715683}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05004686176149509
        size_b: 0.09949619771654519
        thickness: 0.018545301149574336
        pose: {x: -0.10350917233394766, y: -0.09721205640337405, yaw: 1.8110366438681496}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.048640222888967646
        size_b: 0.04446906037403376
        thickness: 0.01845300919929015
        pose: {x: -0.002705805951608262, y: 0.019804715403202847, yaw: -1.7280059207650258}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04920952660456612
        size_b: 0.0826797406898678
        thickness: 0.014114977902773444
        pose: {x: -0.1014119019632448, y: 0.0283318011130124, yaw: -1.6052641995904555}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05464334981405885
        size_b: 0.09472035763059813
        thickness: 0.012227408058258463
        pose: {x: 0.052254662993624246, y: 0.036616738572312346, yaw: 0.46512537075950844}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07599443368451753
        size_b: 0.09909203113805681
        thickness: 0.018498279779177774
        pose: {x: 0.003582788237792317, y: -0.04888011990931675, yaw: 1.9126381888431379}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05874545995029355
        size_b: 0.06349274104759545
        thickness: 0.016993259371143647
        pose: {x: 0.07126179754044859, y: -0.08871124569450489, yaw: 0.3759512833812484}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.069462807483526
        size_b: 0.04248732158000385
        thickness: 0.01657177356034695
        pose: {x: 0.0263797591226623, y: -0.08369826947344741, yaw: 2.595183475096074}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0525391402277173
        size_b: 0.08462858452801467
        thickness: 0.010506829713682999
        pose: {x: 0.012654356367904643, y: 0.04203808663710937, yaw: 2.242393956223057}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04725461107127928
        size_b: 0.07743604112475339
        thickness: 0.016961224525797382
        pose: {x: 0.10901303986644245, y: -0.09535946619329473, yaw: -1.8429882655103806}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06039633093448634
        size_b: 0.04107338622057069
        thickness: 0.011665629421640063
        pose: {x: -0.09767238009287962, y: 0.0875296366382945, yaw: 2.929029268883}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08271140300970412
        size_b: 0.07766759785064418
        thickness: 0.017736007980625683
        pose: {x: -0.05082402317082002, y: -0.04857527414159671, yaw: 2.025700087217799}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0634786825590607
        size_b: 0.06182633931698498
        thickness: 0.019925473493080416
        pose: {x: -0.08649442961819025, y: 0.013860353878954623, yaw: -0.9987074865831156}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04716923401007175
        size_b: 0.0656599919345443
        thickness: 0.018137351795364125
        pose: {x: -0.08848595703501408, y: 0.09139857814244406, yaw: 1.1295221375266866}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08541897804765972
        size_b: 0.04533943956171567
        thickness: 0.017632884559555792
        pose: {x: -0.012067017432433685, y: -0.08449294592722212, yaw: -1.9662616770840207}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.046593876047265725
        size_b: 0.09149868296973279
        thickness: 0.010843355217048729
        pose: {x: 0.07855172839404022, y: 0.031015177846257156, yaw: 1.2455856152926845}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.043938933595852984
        size_b: 0.04896280111058463
        thickness: 0.018758912859991858
        pose: {x: -0.05659052624833119, y: -0.04688036126537959, yaw: 0.7535938327453771}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04558264049763186
        size_b: 0.05033855262984083
        thickness: 0.01306010656513873
        pose: {x: 0.119208024863877, y: -0.05116939896298215, yaw: -2.804366344737328}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07416167314934749
        size_b: 0.09596321373120478
        thickness: 0.015365338571947797
        pose: {x: -0.07371651559581456, y: 0.012050773715556934, yaw: -2.081985037992802}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08237667013760303
        size_b: 0.04378006836533522
        thickness: 0.010227977089880972
        pose: {x: 0.04380699658735042, y: -0.07918884465437441, yaw: -0.4855861499839276}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08574639866857289
        size_b: 0.06884221266736827
        thickness: 0.01011882807881513
        pose: {x: -0.04752948419672422, y: 0.008899843483296876, yaw: -1.731096365506569}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04573770234460602
        size_b: 0.060107945516357564
        thickness: 0.01342769991553042
        pose: {x: 0.06776263521628664, y: 0.08072126246264094, yaw: -0.8707319436068461}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.045172446037069096
        size_b: 0.04866540238676258
        thickness: 0.011854302579177455
        pose: {x: -0.1127552027908458, y: -0.03774542062425408, yaw: -1.5359266151612967}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04810401635290327
        size_b: 0.05719351687723928
        thickness: 0.010526793411314137
        pose: {x: -0.0575855371867279, y: -0.06844606588159806, yaw: -2.59032416721446}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08590684446768564
        size_b: 0.09701887792843697
        thickness: 0.012222697716231131
        pose: {x: -0.12237281751854931, y: 0.09513549797555218, yaw: -0.7912949092610115}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04972490238280752
        size_b: 0.0453664526879911
        thickness: 0.015463930883790701
        pose: {x: -0.017132137820169455, y: -0.0478493931204962, yaw: -1.786405332622166}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08106916583519498
        size_b: 0.0724551759554584
        thickness: 0.01446630519631989
        pose: {x: 0.09816958125131545, y: 0.0285073200117192, yaw: -0.40858178371894427}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09825948679814613
        size_b: 0.06693638878281813
        thickness: 0.010930779567065951
        pose: {x: -0.07824420150772017, y: 0.07617681537444912, yaw: -0.5539696545082684}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.041487584281132195
        size_b: 0.041036817338382416
        thickness: 0.014374153002968713
        pose: {x: 0.010718679376001405, y: 0.025218805752202977, yaw: -2.4727322489018912}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06274146344440133
        size_b: 0.05127650397838021
        thickness: 0.0177993394760378
        pose: {x: 0.020584121595173602, y: 0.10298911994146365, yaw: -1.3455301177283965}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07986105302955786
        size_b: 0.06356793820581043
        thickness: 0.01690331527564829
        pose: {x: -0.08877008764152275, y: -0.02942806304914193, yaw: 1.3932905947071914}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08600558289676166
        size_b: 0.04449080012193831
        thickness: 0.013057199717086555
        pose: {x: 0.09242289493554601, y: -0.014379317869086652, yaw: 2.856318700889286}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09501696954215205
        size_b: 0.09000765433223465
        thickness: 0.016024792142853017
        pose: {x: -0.08480935109904653, y: -0.00928886961519057, yaw: -2.7492943235782032}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040055179041442485
        size_b: 0.04467739760041093
        thickness: 0.01811453675540638
        pose: {x: -0.005424707768864167, y: 0.10748958505908199, yaw: -2.4040093579076376}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04765184460954625
        size_b: 0.08249308196470814
        thickness: 0.012421306882694117
        pose: {x: 0.000661993767103658, y: 0.045528357317672935, yaw: 2.147458744268408}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06739289080860454
        size_b: 0.09146631569713676
        thickness: 0.013143121450945079
        pose: {x: 0.062387691719422246, y: 0.060655380334623435, yaw: 0.09142563632441725}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05367956477910979
        size_b: 0.07902991642146272
        thickness: 0.019695623701524494
        pose: {x: -0.08567032059923729, y: 0.06921561803379121, yaw: -1.4738906154819102}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04509594037266443
        size_b: 0.0742607865802799
        thickness: 0.015227413987368908
        pose: {x: 0.020358873484002605, y: 0.11145014538558798, yaw: -1.1777921381626897}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09417227863554883
        size_b: 0.07807832947857574
        thickness: 0.011676501200287914
        pose: {x: 0.13280299386592986, y: -0.042518604177267355, yaw: 2.005850339985181}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05171032726315501
        size_b: 0.06077088430805684
        thickness: 0.012304352701669819
        pose: {x: -0.09614567985358062, y: 0.09573931821486795, yaw: 0.08640598033932667}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06917645086211356
        size_b: 0.05739662424338457
        thickness: 0.01773365863390183
        pose: {x: 0.0152479589419834, y: 0.04144726190293324, yaw: 0.13890732792464888}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08761374425968393
        size_b: 0.0897232599678881
        thickness: 0.012869735733790551
        pose: {x: 0.019746731013244395, y: -0.050867085185092045, yaw: 0.0614267512204294}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.045863786187321405
        size_b: 0.04141189285307336
        thickness: 0.015438331588623927
        pose: {x: -0.1014225567265331, y: 0.03472342309058829, yaw: 1.8965514521528073}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07949445845435518
        size_b: 0.056887011645493174
        thickness: 0.012627342814567377
        pose: {x: -0.10424272047477603, y: 0.00831154495141298, yaw: -2.2027398581158164}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07015933648171908
        size_b: 0.09013585546959224
        thickness: 0.014112782434653578
        pose: {x: -0.0035260753184538692, y: 0.06255477577499724, yaw: 0.5978965422454405}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06970021581391411
        size_b: 0.04812272267944311
        thickness: 0.014669548941004897
        pose: {x: 0.1317925797922872, y: -0.06640674299698972, yaw: 2.5303896532257983}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07037383801231537
        size_b: 0.08702949067355278
        thickness: 0.010832394762869808
        pose: {x: -0.01155194941503268, y: -0.052626888525645135, yaw: 1.8917595804759397}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08102232956368151
        size_b: 0.08702538361592019
        thickness: 0.011747814670225294
        pose: {x: -0.0996944843467527, y: 0.09298417863500208, yaw: -1.8906593582072921}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0513846029531348
        size_b: 0.09487168916287647
        thickness: 0.01204205734568365
        pose: {x: 0.11581393291491912, y: 0.0154759815899298, yaw: 1.0711008168622733}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07655621724301749
        size_b: 0.05467140796441619
        thickness: 0.015582774190804023
        pose: {x: 0.10773959723979684, y: -0.056082948146246814, yaw: -1.7716400467094318}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06018143610432007
        size_b: 0.0863289452617077
        thickness: 0.014634510390659494
        pose: {x: -0.10584911697562999, y: 0.05526352221554449, yaw: -0.7036166036646674}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04645913390877568
        size_b: 0.051090632456391394
        thickness: 0.019330691530275425
        pose: {x: -0.10627127714794253, y: -0.012709623339764109, yaw: 1.4218097970978478}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09918364072902433
        size_b: 0.08915173830908593
        thickness: 0.010007923375829137
        pose: {x: -0.11745449751347235, y: -0.07923994147877048, yaw: 1.1127205970276126}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07645674389493969
        size_b: 0.08849348060016968
        thickness: 0.01983763159707674
        pose: {x: -0.0006587096773818524, y: -0.048545371126230336, yaw: -1.0878351624003129}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08268436893230902
        size_b: 0.08105884760107629
        thickness: 0.016365370211921637
        pose: {x: 0.011169227605371226, y: 0.07828210557574265, yaw: -3.01561775187107}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06803522058817141
        size_b: 0.051590438360762936
        thickness: 0.01970013363799428
        pose: {x: 0.07651728029016266, y: 0.0005200087437494394, yaw: -1.567153179971287}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05426959833461972
        size_b: 0.06953907268991544
        thickness: 0.012950173079307563
        pose: {x: -0.01525152946676195, y: 0.05485221972608069, yaw: 0.9803840148262193}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07954860459330104
        size_b: 0.07443552144468482
        thickness: 0.01526570563916774
        pose: {x: -0.13781554507323418, y: -0.0010209271843018008, yaw: -1.1162111833579131}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09232720405791883
        size_b: 0.049178246096368984
        thickness: 0.017437545757268684
        pose: {x: 0.06495822850130065, y: 0.09413366275910229, yaw: 0.5974989458880668}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04240926107170627
        size_b: 0.042918804620667717
        thickness: 0.010645939850154256
        pose: {x: 0.14350876828105777, y: -0.0072574566333156905, yaw: 1.4829365386252933}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0659596009909027
        size_b: 0.062004949976171286
        thickness: 0.01679200705443299
        pose: {x: -0.00716111908682926, y: -0.04361198510475732, yaw: -2.0361152738203825}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08504043899420856
        size_b: 0.04963352798115091
        thickness: 0.01911021971538212
        pose: {x: 0.05606412473114412, y: 0.0921648593763782, yaw: -1.7903922927124558}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0870264063679411
        size_b: 0.09205696034839603
        thickness: 0.017052448415681057
        pose: {x: -0.03621049698861156, y: 0.03547633070290479, yaw: 2.9029053047129567}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06401700445944285
        size_b: 0.04719257905595803
        thickness: 0.010292295454502524
        pose: {x: -0.1233220367427636, y: -0.10541197062582133, yaw: -3.0886277745640114}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.045681629320293016
        size_b: 0.06437895253419723
        thickness: 0.011801526584023598
        pose: {x: -0.026940780366192147, y: 0.10787995966876841, yaw: 2.0415420163429987}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08413705155843845
        size_b: 0.0716110307816134
        thickness: 0.01146380520759738
        pose: {x: 0.1313470662506462, y: -0.013353070891472842, yaw: -1.7546109947059267}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08925539991239874
        size_b: 0.061426582517350545
        thickness: 0.010670867246794023
        pose: {x: 0.040699124284585386, y: -0.023168615566364806, yaw: -2.599619609379131}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05244720548180844
        size_b: 0.05159065735363782
        thickness: 0.019030041865539728
        pose: {x: -0.04432612514772311, y: 0.04817258388083477, yaw: -1.3392949266355463}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08603391804805648
        size_b: 0.06854123763295766
        thickness: 0.019198274287607488
        pose: {x: 0.10288598526712334, y: -0.04071573929764169, yaw: -1.931667822422701}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06848656272471795
        size_b: 0.057486797926783934
        thickness: 0.013947000711158578
        pose: {x: 0.018785819339506654, y: 0.08731756570245165, yaw: -1.8877281087383861}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09880198048566019
        size_b: 0.08778521969301056
        thickness: 0.01994951476736988
        pose: {x: 0.0387431118828008, y: 0.01826268150152463, yaw: -3.1329702533209964}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06663266967225406
        size_b: 0.04122830827252908
        thickness: 0.011944861571887958
        pose: {x: 0.13710271330072688, y: 0.022550282250670392, yaw: -1.4552091153809483}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04915049184436552
        size_b: 0.09116236035609811
        thickness: 0.012841529361438292
        pose: {x: -0.0358962263450846, y: -0.035282524784043603, yaw: -1.9649375468272332}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04074397714773093
        size_b: 0.08365015820012102
        thickness: 0.016722145219370262
        pose: {x: -0.01642303921769145, y: -0.04835702427560777, yaw: -2.8776623063358526}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06699130608058028
        size_b: 0.08940259044696153
        thickness: 0.014058938216557692
        pose: {x: 0.08760909423677751, y: -0.10393841535004367, yaw: -1.5757094855108094}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06573052887930841
        size_b: 0.05575551191476852
        thickness: 0.01557683556054197
        pose: {x: -0.024761363656165762, y: 0.058804713761460785, yaw: -3.0845135782046054}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.053582691715380305
        size_b: 0.06749034479569796
        thickness: 0.011274697127113398
        pose: {x: 0.1524133945444545, y: -0.10182030666447231, yaw: -2.9168332781276383}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052921131846213214
        size_b: 0.09086936976307919
        thickness: 0.016169419874311804
        pose: {x: -0.1060963386646681, y: 0.010104993427179881, yaw: 0.00937090869935897}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07292222301528906
        size_b: 0.08117859519687426
        thickness: 0.019593493334738015
        pose: {x: 0.06063223475609589, y: -0.04214834532921388, yaw: 2.068008219492012}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05948632167868862
        size_b: 0.09808220303790592
        thickness: 0.012159511401871326
        pose: {x: 0.09441475234723881, y: -0.0920073483169018, yaw: 2.094520928443816}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06828625374932837
        size_b: 0.08179556328752118
        thickness: 0.012807822566129527
        pose: {x: -0.08567096001515083, y: 0.014204307557087514, yaw: -0.7086099248747781}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.044835356670619164
        size_b: 0.08509873672138785
        thickness: 0.013438208495689892
        pose: {x: 0.15195354808764364, y: -0.07650459150930888, yaw: 2.9191009833219796}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06857943505137477
        size_b: 0.08437824881018327
        thickness: 0.017414762666226546
        pose: {x: -0.08912591338810304, y: 0.09634174842004607, yaw: 0.525292978261175}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08671479461573617
        size_b: 0.06550204117175654
        thickness: 0.01608100555079678
        pose: {x: 0.09319706999260308, y: 0.027805016075164828, yaw: -2.1592289752809526}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07498399596593558
        size_b: 0.08591287223152014
        thickness: 0.014136984709923642
        pose: {x: -0.004070367060225559, y: 0.01521190896562754, yaw: -3.0816467519084676}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09536940756803028
        size_b: 0.07049353336121508
        thickness: 0.012819188050285323
        pose: {x: 0.020320994122649233, y: -0.0061775896244519735, yaw: 0.9368452653588051}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06285183372377727
        size_b: 0.09497966654349803
        thickness: 0.01838388189606647
        pose: {x: 0.013075295394800658, y: -0.10626227482437732, yaw: 1.0461764613514086}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09686631278333827
        size_b: 0.0934674690086092
        thickness: 0.0148398942481766
        pose: {x: -0.121104041007064, y: 0.03250747683130407, yaw: 2.3937948142338943}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.053873499169802816
        size_b: 0.07863706715105072
        thickness: 0.016360947392602673
        pose: {x: 0.03516190421755695, y: 0.08688795814921445, yaw: 2.425609509985141}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07335473865381037
        size_b: 0.04806870503355773
        thickness: 0.016012237308600324
        pose: {x: -0.10660111909130479, y: -0.09120015168722487, yaw: 2.4777886946493624}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04801525040361648
        size_b: 0.09441649452185302
        thickness: 0.010314566442824337
        pose: {x: 0.10710041056417992, y: -0.010751471126675124, yaw: 0.28258410786137}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04039635608441683
        size_b: 0.06988667299051117
        thickness: 0.010686945943125161
        pose: {x: 0.15416589154113106, y: -0.007024002973330699, yaw: -1.935353434130442}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04388130047317418
        size_b: 0.04070685289319093
        thickness: 0.015491645367879454
        pose: {x: 0.07976719177580685, y: -0.10000412716465454, yaw: 2.6061605251058486}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06774400293381341
        size_b: 0.0769884219971628
        thickness: 0.019615227402660723
        pose: {x: -0.06746203164856333, y: 0.017897521799404487, yaw: 1.963070643276236}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06039778073724508
        size_b: 0.05110591439840126
        thickness: 0.0118042945179757
        pose: {x: 0.08640249162090408, y: 0.08694005567744138, yaw: -2.4855648928925405}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08448174708167175
        size_b: 0.0840056470735964
        thickness: 0.0167859011477317
        pose: {x: 0.09526055010321158, y: -0.023547824039405724, yaw: -0.5662640791894189}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06734464228256389
        size_b: 0.06366034185517658
        thickness: 0.01718482606240812
        pose: {x: 0.03853123059972616, y: 0.010979142483486748, yaw: 0.7092193124373658}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06781163840294693
        size_b: 0.05239478275306457
        thickness: 0.01286721739553303
        pose: {x: -0.043337908689742785, y: 0.07516180758269797, yaw: -2.42762181738965}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04938504036587617
        size_b: 0.06160601606830454
        thickness: 0.011728437076722902
        pose: {x: -0.11364314545025335, y: 0.04126760466894508, yaw: 1.4221590793123404}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05558501586218863
        size_b: 0.08085782726862657
        thickness: 0.018791169818409677
        pose: {x: -0.039282619607655694, y: 0.01722160057968211, yaw: -1.2417641394042669}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0536652722884485
        size_b: 0.07634910689316751
        thickness: 0.015291525066716709
        pose: {x: 0.021710955853429803, y: -0.02774822883369485, yaw: -0.3042592557719188}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04248495377303551
        size_b: 0.06545362898521909
        thickness: 0.01532164894783581
        pose: {x: 0.08349692397173909, y: 0.012061831308811284, yaw: -2.2534639844785938}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09176453716270623
        size_b: 0.055887801757754055
        thickness: 0.014931221646373161
        pose: {x: 0.0317790702678044, y: 0.08295329434420622, yaw: -1.3970479724270202}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06560346497508736
        size_b: 0.08572415469329558
        thickness: 0.010221974170040117
        pose: {x: -0.048699531353052855, y: 0.03234019520003803, yaw: 1.5278817073141608}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07973709201003668
        size_b: 0.08145867781793156
        thickness: 0.015014476954892553
        pose: {x: 0.05393456870296315, y: -0.08678876972993892, yaw: -1.8506171826409636}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06358011841434344
        size_b: 0.04544079259162504
        thickness: 0.019771605688991337
        pose: {x: 0.10950392369384311, y: -0.043939655690378804, yaw: -1.479528760599852}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0644791344913749
        size_b: 0.045269590387182417
        thickness: 0.019436686158083354
        pose: {x: -0.0883026938060809, y: -0.03968542839536626, yaw: 0.384329848594104}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09222888416555595
        size_b: 0.08066512371661272
        thickness: 0.014564408458688567
        pose: {x: 0.10748100108229686, y: 0.02837183172403346, yaw: -0.04161880483354752}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05977330678402368
        size_b: 0.07670854199404359
        thickness: 0.011994980715955717
        pose: {x: -0.09111688447596934, y: 0.10171114820900345, yaw: 0.8568505374094237}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04630374001322255
        size_b: 0.04232275601022944
        thickness: 0.01312959515585425
        pose: {x: -0.05767061665472134, y: 0.031684835438319583, yaw: 1.5013508627948893}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.053982137964861454
        size_b: 0.09745076555843885
        thickness: 0.01578854372357768
        pose: {x: 0.13122408354706233, y: -0.005341833746484361, yaw: 2.59771848426976}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08322488028047571
        size_b: 0.0704952254618037
        thickness: 0.014027828451360105
        pose: {x: 0.1222604712041502, y: -0.10585601188711569, yaw: 1.949387907232576}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07141305562797406
        size_b: 0.04339566367328137
        thickness: 0.019945609340586003
        pose: {x: 0.03432695627154135, y: 0.05758665399809035, yaw: 2.8686310015722336}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09192913499014596
        size_b: 0.054542675911113475
        thickness: 0.0160313151815054
        pose: {x: 0.043079893566402405, y: -0.028403180591569127, yaw: -1.810341063483033}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08837690475875737
        size_b: 0.05186846613937763
        thickness: 0.0117088250827897
        pose: {x: -0.025800880719674707, y: -0.10684914385859542, yaw: -2.8675617635190993}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06178194035209893
        size_b: 0.07443188867138509
        thickness: 0.01321828875946983
        pose: {x: -0.14367729133042964, y: 0.05483508061892786, yaw: -2.680582249090012}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09271414217988655
        size_b: 0.0514248116346845
        thickness: 0.01402977864258382
        pose: {x: 0.09164231536463877, y: -0.0733660448115778, yaw: 1.9403004084196525}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05659522718988351
        size_b: 0.08719261279167789
        thickness: 0.01772592008023932
        pose: {x: -0.02906907183259902, y: -0.024617322472685818, yaw: 3.1019072840080044}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05015179151755194
        size_b: 0.050834552231951206
        thickness: 0.01833185080407347
        pose: {x: 0.1543879910472171, y: -0.048875347023617004, yaw: -0.9502312842370464}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08670314988413072
        size_b: 0.04024218865296939
        thickness: 0.01988518990312827
        pose: {x: 0.07925908158888564, y: 0.042058388813384084, yaw: -1.826564289138321}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04235399029273502
        size_b: 0.06434947080300715
        thickness: 0.010175743816231675
        pose: {x: -0.13847943352482014, y: 0.11339586610925267, yaw: 0.6333615812938431}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04632508401706535
        size_b: 0.09879609615901366
        thickness: 0.010752711697020828
        pose: {x: -0.12846511310662934, y: -0.10691398067551668, yaw: -2.1885018329386914}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0553107690921006
        size_b: 0.04655186383207438
        thickness: 0.01908539761914267
        pose: {x: -0.10456150645941734, y: 0.08219364567601138, yaw: 2.047846080947636}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04303043882390007
        size_b: 0.09044512909878927
        thickness: 0.016060789922484345
        pose: {x: 0.1476813161304795, y: -0.056124523191328955, yaw: 2.388790977408936}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07853622570015048
        size_b: 0.07114118313799699
        thickness: 0.012257288516871606
        pose: {x: -0.10959688965898925, y: -0.026291215682506433, yaw: -0.9136166169760176}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0959462373620457
        size_b: 0.08284323815981687
        thickness: 0.017806960573865643
        pose: {x: 0.044332669393142635, y: 0.0619800567269941, yaw: 0.6273498299130362}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06667096234975475
        size_b: 0.08504866149561402
        thickness: 0.0145004290963618
        pose: {x: 0.05497665726920192, y: -0.06279308209076807, yaw: 2.1711982407165245}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06829712322777462
        size_b: 0.09507484750088058
        thickness: 0.017548735463299114
        pose: {x: -0.1506508999651796, y: 0.06687190188565222, yaw: 2.3841580822849764}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06373672749947788
        size_b: 0.047561698961337155
        thickness: 0.014223266987067093
        pose: {x: 0.08541322364573686, y: -0.008961142385250476, yaw: 1.4487225767483176}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04825192267464056
        size_b: 0.05296645866478202
        thickness: 0.01535715008846254
        pose: {x: 0.1454940736247104, y: -0.0013225378422929701, yaw: 2.885058600973503}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05989132624361567
        size_b: 0.040076420910819845
        thickness: 0.017613048161104226
        pose: {x: -0.061924687675581985, y: -0.04132215317218377, yaw: -0.2659022319705082}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07113182293376233
        size_b: 0.08055394916949773
        thickness: 0.011368672908891186
        pose: {x: 0.08065400563924813, y: 0.06844584484564313, yaw: -2.2431330693292946}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.048137067649704254
        size_b: 0.062202832616339854
        thickness: 0.016960871808917047
        pose: {x: -0.13866701231684928, y: -0.03467672293935911, yaw: -3.1407661643058615}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08651494743154882
        size_b: 0.09460308796600078
        thickness: 0.012809641752388025
        pose: {x: -0.0028370324637361777, y: -0.04739035288984429, yaw: -1.0546786002066}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06791382875153568
        size_b: 0.09428954902322681
        thickness: 0.013288702723754221
        pose: {x: 0.08638837546391805, y: 0.08131565867774335, yaw: -2.8683620677471824}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04543303194821048
        size_b: 0.07061678850496414
        thickness: 0.01777390083641272
        pose: {x: 0.07614116302076732, y: -0.08195595966264525, yaw: -2.475062521511056}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05052695911466557
        size_b: 0.06344802920601064
        thickness: 0.016348748650962426
        pose: {x: -0.022202767435908072, y: 0.09163001921367422, yaw: 0.9892324019666461}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09357092506898934
        size_b: 0.054434163434386416
        thickness: 0.010362759329643421
        pose: {x: 0.14849004209009167, y: -0.0920280634253045, yaw: -2.2056971662430893}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06821131702998455
        size_b: 0.047158428444276826
        thickness: 0.017496347018320133
        pose: {x: -0.13260869089760927, y: 0.0859002415119228, yaw: -1.7843683825880399}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07143830748798251
        size_b: 0.048919037054649075
        thickness: 0.014470473799286634
        pose: {x: -0.017442380565922427, y: 0.006516095912862174, yaw: 1.0899765651544913}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0709967258397653
        size_b: 0.06182945349955332
        thickness: 0.011563702187901752
        pose: {x: 0.08105670066938933, y: 0.05281350528225995, yaw: 1.3118451015591939}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07773983652113048
        size_b: 0.09266759457855409
        thickness: 0.012124654919940083
        pose: {x: 0.06252731433344144, y: -0.06735499907818329, yaw: 0.5367754499952344}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.042106228185726846
        size_b: 0.09375014569642104
        thickness: 0.019304868863954775
        pose: {x: 0.05548256836374894, y: -0.0005427976543223561, yaw: -2.798814691373221}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.047745972930893325
        size_b: 0.0854769086295955
        thickness: 0.018930482174398168
        pose: {x: 0.13492328873802928, y: -0.07485794451524024, yaw: -1.1182682436939397}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0778911466339296
        size_b: 0.07443570196962362
        thickness: 0.011552444033203785
        pose: {x: -0.024224725939546176, y: 0.09229799226676177, yaw: -2.9509989739181144}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08369223769260524
        size_b: 0.09331882895038987
        thickness: 0.011618008792907124
        pose: {x: 0.10996184746120044, y: 0.06309890652108391, yaw: 0.7603958713744734}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08892398168051233
        size_b: 0.05077450504168858
        thickness: 0.013915127564050039
        pose: {x: -0.06476730900951753, y: -0.0032982793303776917, yaw: 1.7841876938135561}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06965980147590191
        size_b: 0.07983993395895295
        thickness: 0.01417267554608092
        pose: {x: 0.025946889835646476, y: -0.016751990065407882, yaw: -0.37164500677728896}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06319690429715495
        size_b: 0.0968627836126407
        thickness: 0.01631781171188359
        pose: {x: 0.10476305322842037, y: -0.10284223609760773, yaw: -1.7105769573213916}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04444535257380097
        size_b: 0.07327997502638631
        thickness: 0.01525240397853543
        pose: {x: 0.03095757113928771, y: -0.11336355818317512, yaw: 2.1259280517463655}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06976944236269768
        size_b: 0.094281524200253
        thickness: 0.013638744327616473
        pose: {x: -0.07369945220027303, y: -0.11557417795413652, yaw: 0.018602979292385857}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05214447428763141
        size_b: 0.06923071584913319
        thickness: 0.018821888348564318
        pose: {x: 0.07152005856699453, y: 0.01487226252522958, yaw: 2.440029342668045}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0422153202251782
        size_b: 0.07501035890235364
        thickness: 0.01692670098731545
        pose: {x: -0.05960539910585173, y: 0.10938567013144491, yaw: -3.0667773940169054}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05694019204561511
        size_b: 0.09152885209942822
        thickness: 0.019014990040290315
        pose: {x: -0.052382947406974883, y: 0.05482295348738067, yaw: 2.655690281760501}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047619317666880726
        size_b: 0.06102724282803484
        thickness: 0.010856324570254584
        pose: {x: 0.07361046357435931, y: 0.10244504385817871, yaw: -2.335914142316656}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05701715850670727
        size_b: 0.07364717367161797
        thickness: 0.010014503413840446
        pose: {x: 0.1362381073260371, y: 0.07603985416687711, yaw: 0.6137922118475996}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051866781757958405
        size_b: 0.046593818679832595
        thickness: 0.013505336808501692
        pose: {x: 0.1531756106239175, y: 0.014534223252946912, yaw: 1.6902708475725667}
        target: false
        density: 700.0
