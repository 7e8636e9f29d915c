suite: r3
version: 1
seed: 1003
generator: "make_suites v1: random_scene(n_objects=3, n_targets=1, shapes=default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05418402401935874
        size_b: 0.045154548747566636
        thickness: 0.015540460713473772
        pose: {x: -0.14723227977138809, y: -0.058842119016811856, yaw: -1.349378034170404}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0899683464253972
        size_b: 0.04390514537987696
        thickness: 0.011872477867294702
        pose: {x: -0.03311069269838535, y: -0.04869317949817757, yaw: -1.5548963545991408}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06411084792491545
        size_b: 0.07485315340814327
        thickness: 0.019886488926575123
        pose: {x: 0.07073013506214462, y: -0.007505562852049508, yaw: -1.309714015322961}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05344248657264971
        size_b: 0.09270638204277992
        thickness: 0.01931642732614646
        pose: {x: 0.05922936059658332, y: -0.07897404843575045, yaw: 2.3371582783069567}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05714307494125355
        size_b: 0.06168737012714528
        thickness: 0.016204505645870795
        pose: {x: -0.03740492511384408, y: 0.06273483119868184, yaw: 2.0332998708723427}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08734211223572719
        size_b: 0.08075227961965173
        thickness: 0.011574044882995444
        pose: {x: 0.06113434157648201, y: 0.06763299158725614, yaw: 2.453341619537575}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07973049965154794
        size_b: 0.07984110796955834
        thickness: 0.013629839675598717
        pose: {x: 0.03985711280905499, y: 0.05879592419425625, yaw: 2.3490790470110747}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07059747900839757
        size_b: 0.08583757414462626
        thickness: 0.015760732530200626
        pose: {x: 0.1367206621941949, y: 0.04694956005164069, yaw: 2.0680966274980035}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07567841819044889
        size_b: 0.0893292780711548
        thickness: 0.01618473675359162
        pose: {x: -0.056149212535081164, y: -0.02497919454540888, yaw: 2.772891139804657}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.056817118414389925
        size_b: 0.06042591246049894
        thickness: 0.010637980777544244
        pose: {x: 0.13175833991062483, y: 0.024714098510966898, yaw: -1.1250631766624983}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0830830213735172
        size_b: 0.0934961868416338
        thickness: 0.0196781124614972
        pose: {x: -0.09477717407798587, y: 0.05818636999881788, yaw: -1.0960619275668257}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0966263987563577
        size_b: 0.07937064465080587
        thickness: 0.010775502452832668
        pose: {x: 0.07692120463141691, y: 0.03633346959482736, yaw: -0.5620505902587056}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07642787430324116
        size_b: 0.05515230486774769
        thickness: 0.010346333520509007
        pose: {x: -0.021277022849147148, y: -0.04024003799675546, yaw: -0.06325671542421984}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04806289320235874
        size_b: 0.06593374262840662
        thickness: 0.016096070377465722
        pose: {x: -0.06654571768317652, y: 0.0547999080361703, yaw: -0.03536964305566581}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.089336534325273
        size_b: 0.05869771811788849
        thickness: 0.017068531177989805
        pose: {x: 0.060063332062588265, y: 0.055420447609951407, yaw: -1.4132911092519869}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08859334463767948
        size_b: 0.09564579627500432
        thickness: 0.011213060075258633
        pose: {x: 0.05212146376121324, y: -0.00839592118658386, yaw: -2.337324453158968}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05944174188381822
        size_b: 0.05239014701960004
        thickness: 0.015548487119757447
        pose: {x: 0.11738760890350206, y: 0.097023939707327, yaw: 0.16942678282082912}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09901094295151569
        size_b: 0.07217122359332512
        thickness: 0.014306807010699914
        pose: {x: -0.007279984705583803, y: 0.08564462881991153, yaw: 1.3976104558247888}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06377050405352197
        size_b: 0.057870572790474244
        thickness: 0.01411816724712648
        pose: {x: -0.10642003653374497, y: 0.022027101467120974, yaw: -1.7277829825960664}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054781787628085686
        size_b: 0.04433749882061519
        thickness: 0.018880581862347652
        pose: {x: 0.1111832347780988, y: -0.08021981498489358, yaw: 2.6516244890368483}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0874416737265096
        size_b: 0.045481672979757796
        thickness: 0.018364938292094648
        pose: {x: 0.060970669520709814, y: -0.02340541316605048, yaw: 0.7142640822047972}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.061137905587326805
        size_b: 0.09730421138819104
        thickness: 0.014246873823755385
        pose: {x: 0.0076248978412316315, y: -0.017574766559483437, yaw: -2.0406399462839278}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06306443272094035
        size_b: 0.07831540692128598
        thickness: 0.014664901642373038
        pose: {x: 0.09083157517024285, y: -0.0034791574494454913, yaw: 2.3866323530713665}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0440388736362372
        size_b: 0.07072729704301352
        thickness: 0.015535318452875198
        pose: {x: -0.13505129895979612, y: -0.0027478103830112233, yaw: 0.6454725775997026}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06790718054820932
        size_b: 0.08658235057833748
        thickness: 0.019205138477708952
        pose: {x: 0.13122977168939373, y: -0.07824448028005823, yaw: -2.076492568599266}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0773727320181082
        size_b: 0.04839010442804058
        thickness: 0.018793559148857594
        pose: {x: -0.04824678253199269, y: 0.061750208954907265, yaw: 1.3267531913800354}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07018076438448463
        size_b: 0.08265868001838919
        thickness: 0.016109622575157037
        pose: {x: -0.11369145127739076, y: -0.019977020319266084, yaw: 1.9643124235864091}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.053271882000760905
        size_b: 0.09761377526570406
        thickness: 0.01988793130663421
        pose: {x: -0.03247196272210473, y: -0.04588154204454989, yaw: -2.2897589352671943}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07924782253407944
        size_b: 0.06220256605892288
        thickness: 0.010446302336818413
        pose: {x: -0.07916805669537498, y: 0.06426013620131707, yaw: -0.19529862085806204}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08950891744705877
        size_b: 0.09722823242297088
        thickness: 0.013931847429214956
        pose: {x: 0.04173511306955088, y: 0.06558921667348175, yaw: -0.7380866579539291}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07575421782694743
        size_b: 0.06900309289794083
        thickness: 0.014212472516929196
        pose: {x: -0.11958410550366128, y: -0.06987968485805426, yaw: 2.1675228885809394}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.059752777736679266
        size_b: 0.07019727288810938
        thickness: 0.012773866899753053
        pose: {x: 0.1264077445806787, y: 0.11199240204258182, yaw: -0.6506607321805884}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07655739013906995
        size_b: 0.07620973023400773
        thickness: 0.015043630622404018
        pose: {x: 0.07506337265891486, y: -0.011087695013572318, yaw: 1.6975459686254624}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07931096008876883
        size_b: 0.05903908223096868
        thickness: 0.015448210197620117
        pose: {x: 0.10553263817577388, y: -0.0013172751190900223, yaw: -1.5310607326028234}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05313929010376395
        size_b: 0.07072404848259074
        thickness: 0.01103626527815738
        pose: {x: -0.04990807361421118, y: -0.018394187645215915, yaw: 1.2773240629257527}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06607845014545566
        size_b: 0.06052493154609553
        thickness: 0.012462345198108526
        pose: {x: 0.022706471043982546, y: -0.03373696806169618, yaw: -1.4394561678708493}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04927805541209955
        size_b: 0.07400103837240815
        thickness: 0.01785446384780936
        pose: {x: 0.05404718541524153, y: -0.056064518069075184, yaw: 2.6797666295375135}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041308944107289844
        size_b: 0.09187936945937694
        thickness: 0.019688473425768252
        pose: {x: 0.13485430860701378, y: -0.07373236751668528, yaw: -0.3421958829177769}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05785732940544979
        size_b: 0.09432434481471275
        thickness: 0.015638556134038105
        pose: {x: -0.02064585268057051, y: 0.020154416950996207, yaw: -1.2133996640287847}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04381274223362527
        size_b: 0.0505995904555163
        thickness: 0.010051073500136903
        pose: {x: 0.06982742190827759, y: 0.013772417726305747, yaw: 2.8771669587956676}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07407629954212075
        size_b: 0.06116851102770854
        thickness: 0.017107060038238465
        pose: {x: -0.04550535572350614, y: 0.06305908929621179, yaw: -1.1370425318436372}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06963677123233387
        size_b: 0.05690388789541187
        thickness: 0.013241687425466738
        pose: {x: 0.08534627206297121, y: -0.07187784127285017, yaw: -1.6384965357071961}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05779844401052265
        size_b: 0.06910961574557056
        thickness: 0.015500341594787765
        pose: {x: -0.044271402149940575, y: 0.034409488712323466, yaw: 0.5684828361610132}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09930113428909698
        size_b: 0.09661212852662643
        thickness: 0.012253674270215885
        pose: {x: 0.05833233707208907, y: -0.07245215831253347, yaw: 0.189961604952813}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04845143480108632
        size_b: 0.09603690491469363
        thickness: 0.012935684334155014
        pose: {x: -0.008521222295468228, y: 0.10716176404751535, yaw: 2.812697180847752}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07368612335519589
        size_b: 0.05989013493818464
        thickness: 0.01595256454474927
        pose: {x: 0.08605720594077285, y: -0.07302167569470301, yaw: 1.1930599572116112}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09248835600675134
        size_b: 0.051379466827503814
        thickness: 0.011903097959999788
        pose: {x: -0.06377763448838152, y: 0.03365235585804496, yaw: 2.7572957212250184}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09921110844991822
        size_b: 0.06397266276591036
        thickness: 0.01976100570634833
        pose: {x: -0.04329927029804975, y: 0.1007510278286444, yaw: 2.9632845900002938}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06975905035630593
        size_b: 0.04474175739148952
        thickness: 0.016187811053842937
        pose: {x: -0.00325015385939309, y: 0.09390805814326739, yaw: 2.8681723823597416}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08603213757381925
        size_b: 0.09305144193067247
        thickness: 0.017302429613958187
        pose: {x: -0.002164959707359859, y: -0.015301330209765832, yaw: 2.4289653858114972}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09528913762796058
        size_b: 0.04960693138911587
        thickness: 0.018163630150111083
        pose: {x: -0.10170666640018904, y: -0.027938359365445517, yaw: -2.5848076941871168}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06652344911290048
        size_b: 0.04597499694974529
        thickness: 0.01103208997509671
        pose: {x: 0.13506134561692887, y: 0.02177090972632506, yaw: -1.0294616370443337}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09126566011331792
        size_b: 0.09955033038956565
        thickness: 0.015336016810511523
        pose: {x: -0.11825251647004523, y: -0.007916335706308592, yaw: -0.8790679928050058}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.078871809041308
        size_b: 0.0441183410852969
        thickness: 0.014588720959014496
        pose: {x: 0.1091548858081012, y: -0.07654145169313324, yaw: -0.6998980162632953}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06259030214920619
        size_b: 0.08230367381006568
        thickness: 0.015225959325378183
        pose: {x: 0.0366500335060487, y: -0.07284703889750985, yaw: -3.0542227551406658}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07600834994343253
        size_b: 0.0422153787089329
        thickness: 0.01206811477503356
        pose: {x: -0.12157318983303164, y: -0.022271124862550798, yaw: 1.3763331286042142}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07533008610887737
        size_b: 0.07098230675417205
        thickness: 0.016451503760287662
        pose: {x: 0.13594563767263798, y: -0.010572563487845799, yaw: 1.529344677982146}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.057616666582105146
        size_b: 0.09427081856653927
        thickness: 0.018933730166218094
        pose: {x: 0.1248588549977244, y: -0.07912636600537692, yaw: -2.308809440686438}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08148043338200843
        size_b: 0.05024857301320436
        thickness: 0.011361724342280758
        pose: {x: -0.10107382279686206, y: 0.05443215821969255, yaw: 2.4831153065063862}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06727756828465603
        size_b: 0.0563732614811506
        thickness: 0.013868887827832795
        pose: {x: 0.08326462572601465, y: 0.10194195665415759, yaw: -0.28976368382758366}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06253476412596082
        size_b: 0.05253752037093554
        thickness: 0.012884989155601587
        pose: {x: 0.08633189884919476, y: 0.012286535122871894, yaw: 1.6326708866158102}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.055271041798713574
        size_b: 0.0458158387337336
        thickness: 0.0159817759482261
        pose: {x: 0.03164653543791926, y: 0.10989528057659206, yaw: -1.6622364240802623}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0913341984088894
        size_b: 0.06397519492858263
        thickness: 0.017866845554656414
        pose: {x: 0.06675940256517582, y: -0.05229793352634875, yaw: -1.953760572990696}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04044949529028205
        size_b: 0.04123911820939152
        thickness: 0.012961210590703813
        pose: {x: -0.14962295943331433, y: -0.1175448306242151, yaw: -3.137956835781075}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07310383553192767
        size_b: 0.0787330604115618
        thickness: 0.01122803958208136
        pose: {x: 0.1147802060585438, y: 0.06432802032510712, yaw: -2.565234223795054}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0973579482731966
        size_b: 0.061997857796885894
        thickness: 0.01024066476216026
        pose: {x: 0.03887191451480562, y: -0.008556776906483626, yaw: 2.833184658107445}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0705899577545305
        size_b: 0.0819840565417244
        thickness: 0.019550999339572963
        pose: {x: 0.10135157822694071, y: -0.043319981747409295, yaw: 1.4983478949265958}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05683993547029792
        size_b: 0.07388872710338754
        thickness: 0.012147169264927656
        pose: {x: 0.06670716874996188, y: 0.08641394702540955, yaw: 1.1974798214416165}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08545331961161719
        size_b: 0.05411489561070845
        thickness: 0.01759835095537939
        pose: {x: -0.12171274680024577, y: 0.07116032849288173, yaw: 2.653424350265923}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0445194975112895
        size_b: 0.07737792335249155
        thickness: 0.016763576664061496
        pose: {x: 0.00036526069616965584, y: 0.0680255658826941, yaw: -2.9405861368280624}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.051592834530966934
        size_b: 0.04397274607432565
        thickness: 0.016527559921435446
        pose: {x: 0.09989099761186607, y: 0.10948333956569575, yaw: 1.444104147959731}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09395843053247942
        size_b: 0.04990415177251344
        thickness: 0.017433594583926886
        pose: {x: -0.12191390813782607, y: -0.07096930863714307, yaw: 1.586330104742224}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08744671949801747
        size_b: 0.07074995084858164
        thickness: 0.014897803774430469
        pose: {x: 0.11959642314544164, y: 0.06583127519432433, yaw: 1.6695289975907448}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0486258316394558
        size_b: 0.04125325790389263
        thickness: 0.01271354416321465
        pose: {x: -0.06656680279364824, y: -0.016015147850844652, yaw: -2.3096044636411084}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04000756285769017
        size_b: 0.08022974514762161
        thickness: 0.018432546317087004
        pose: {x: 0.008989266468195617, y: 0.01978081733704981, yaw: 0.5628960342663154}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05780211519914749
        size_b: 0.09783324779420835
        thickness: 0.013560490172802139
        pose: {x: -0.09727278922983873, y: -0.01897539162253395, yaw: 2.4161839391171585}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08730479351899295
        size_b: 0.08177584883372874
        thickness: 0.016407058953383402
        pose: {x: -0.008736956089373471, y: 0.02510803767545694, yaw: 1.736013068225704}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041555781020821844
        size_b: 0.09744866891621848
        thickness: 0.017533527314138844
        pose: {x: 0.1359569410054812, y: 0.030220189970623923, yaw: 2.188810754911062}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06369542695834254
        size_b: 0.09100395012409969
        thickness: 0.0186806602520661
        pose: {x: 0.007399913845196948, y: -0.005433201923910724, yaw: -0.7769558375757937}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04959472766456553
        size_b: 0.0603684167472649
        thickness: 0.01107285496600282
        pose: {x: 0.1152002248121792, y: 0.08832823543191604, yaw: -0.5150989898411713}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07123380333700662
        size_b: 0.0639597828003187
        thickness: 0.011456757646090186
        pose: {x: -0.0639335145734059, y: 0.0233068482022456, yaw: 2.367219127651687}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08259503986006264
        size_b: 0.07857091531036255
        thickness: 0.01114367113347511
        pose: {x: -0.11184378214508485, y: -0.005619414931579025, yaw: 0.19648156169809505}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.062194008264406145
        size_b: 0.06799019775315175
        thickness: 0.011794667161595513
        pose: {x: 0.1216587967552222, y: 0.0040885518091432205, yaw: 1.2293946833868192}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05895044648426358
        size_b: 0.04058737932790456
        thickness: 0.011953098046986564
        pose: {x: 0.059397641584074234, y: 0.04613258665920897, yaw: 0.7495365326285124}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06030370844484839
        size_b: 0.06452968787939542
        thickness: 0.013246290633634847
        pose: {x: 0.09298178951207361, y: 0.07910101902332534, yaw: 0.5859433684789002}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04444408033711445
        size_b: 0.09601253597424841
        thickness: 0.016561811303844855
        pose: {x: -0.10917583650132326, y: -0.04374670925298804, yaw: -2.71445020710102}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09281362162076982
        size_b: 0.07216832073818374
        thickness: 0.01824844776458718
        pose: {x: 0.03087576149525237, y: -0.015680498316271094, yaw: -2.443285213322488}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04285898643559776
        size_b: 0.09724999022574932
        thickness: 0.010338153214319943
        pose: {x: 0.10587754683003661, y: 0.06099771284021063, yaw: 1.9615642176038035}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08093936230870201
        size_b: 0.04888113618690697
        thickness: 0.016194171736052018
        pose: {x: -0.1336500242326606, y: -0.08744844730066714, yaw: -2.100729602113077}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0456295995368911
        size_b: 0.09758304098512835
        thickness: 0.011378751847394425
        pose: {x: 0.015987890899874374, y: -0.04297089664250421, yaw: -3.0690985135177167}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04620888711339141
        size_b: 0.08385195490094982
        thickness: 0.011549159764048567
        pose: {x: -0.0376660936178235, y: -0.10336710731736595, yaw: -1.7478140115001009}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09919344619471782
        size_b: 0.09233946339417869
        thickness: 0.0199209606005964
        pose: {x: 0.048407865611229756, y: 0.018938752765159023, yaw: -2.4275556263180165}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054798328512240285
        size_b: 0.06552577239930221
        thickness: 0.01616164310723675
        pose: {x: -0.11907606940463597, y: -0.10715295186438847, yaw: 2.233412494115079}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09674053303383036
        size_b: 0.06169560141239084
        thickness: 0.01997567606346777
        pose: {x: 0.10554207581966221, y: -0.007565463564697561, yaw: -2.3329610373430967}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.040843631995214555
        size_b: 0.0730542270865712
        thickness: 0.015483198315506902
        pose: {x: -0.10051277110297964, y: 0.06793654723208606, yaw: 2.1192709370730283}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07029838691883838
        size_b: 0.07116551217189356
        thickness: 0.01979083302891282
        pose: {x: 0.09404367528144383, y: 0.08352938207642771, yaw: 0.16076804528546873}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09048138193160815
        size_b: 0.07297847268186157
        thickness: 0.01628999763284141
        pose: {x: 0.13143109773932835, y: -0.0506033982553408, yaw: 1.7457539290060433}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.054641919807344966
        size_b: 0.07470558712600198
        thickness: 0.015887867059866646
        pose: {x: -0.09638687567965527, y: 0.04206617185250827, yaw: 0.7735864390351068}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.044245027469782885
        size_b: 0.09473379857986441
        thickness: 0.012886080463666509
        pose: {x: 0.01902869107405797, y: 0.004356252598466531, yaw: 0.13433545551209258}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09031041262653824
        size_b: 0.04357539356125751
        thickness: 0.013539411418164239
        pose: {x: 0.08031263871304486, y: 0.06560793719104455, yaw: 1.7857987987356632}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08697592892256154
        size_b: 0.04125319784078319
        thickness: 0.012536456700629407
        pose: {x: -0.09330851813981043, y: 0.006134454968958564, yaw: -2.406403140231677}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04494013462774297
        size_b: 0.061573237780274404
        thickness: 0.013464037490467158
        pose: {x: 0.10317903510788592, y: -0.09053366745466153, yaw: -2.16547194882338}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07130013758027318
        size_b: 0.07186217650886473
        thickness: 0.012372827615765174
        pose: {x: -0.08745777891549868, y: -0.04348133017357564, yaw: 2.5197034843557393}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09444286925049708
        size_b: 0.04192931032638641
        thickness: 0.016062727925362938
        pose: {x: 0.04665919234673613, y: -0.07188428634896553, yaw: -1.8169076701278195}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09004954554580269
        size_b: 0.08530600415858171
        thickness: 0.013327772661267608
        pose: {x: 0.028315877695761632, y: 0.06592381578279069, yaw: 1.8848191571290807}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09143802466281156
        size_b: 0.09020630989028719
        thickness: 0.012783720932263492
        pose: {x: -0.05111139230038536, y: -0.04246163224664992, yaw: 0.22912303263308553}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06535898300555915
        size_b: 0.05483941354712393
        thickness: 0.01723416027089851
        pose: {x: 0.07738093675885241, y: 0.05167777305826002, yaw: -0.278535809138333}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07020572209737796
        size_b: 0.07572520316714901
        thickness: 0.014839160480212204
        pose: {x: 0.10988678525518644, y: -0.08559430971835437, yaw: 0.20792777385898908}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06754171454181723
        size_b: 0.08605716730889974
        thickness: 0.01747238898418622
        pose: {x: 0.028547073724214195, y: -0.02187770847637345, yaw: 2.774486172952538}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08858881587705722
        size_b: 0.05729354113015908
        thickness: 0.01390474432383082
        pose: {x: -0.030083293796644456, y: -0.09270737933275933, yaw: -2.502062530344179}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05801718008927808
        size_b: 0.07822088712393971
        thickness: 0.015098444303320427
        pose: {x: -0.08193164662233605, y: 0.08622605074140036, yaw: 2.520672229435193}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06157665458886237
        size_b: 0.057312191899043935
        thickness: 0.01909629486600539
        pose: {x: -0.09580013607727472, y: -0.05972437634077672, yaw: 2.719319980342437}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05004475991048632
        size_b: 0.08496282151440987
        thickness: 0.012851605676175385
        pose: {x: -0.14562313945373356, y: -0.0699453097980053, yaw: -3.0663490208652466}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09600731441744717
        size_b: 0.09681268221186119
        thickness: 0.019935147174047
        pose: {x: 0.05905096719256556, y: 0.008967821817895849, yaw: 1.8578491191960627}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09285356546938131
        size_b: 0.04894189620294968
        thickness: 0.01646805291336646
        pose: {x: 0.14192072993033109, y: 0.03442907083802124, yaw: 2.409276037222833}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06003430978878924
        size_b: 0.05289974386041744
        thickness: 0.014930952097392942
        pose: {x: 0.05877898444615379, y: -0.07648629620836726, yaw: -1.0019069842656427}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.042277508767273264
        size_b: 0.04486452988798963
        thickness: 0.010088325567228917
        pose: {x: -0.07779516687644693, y: -0.10167410943964689, yaw: -2.006882575290232}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.053987256818039606
        size_b: 0.09976387277358598
        thickness: 0.01449609130191849
        pose: {x: -0.029649437665891204, y: 0.0664129006235184, yaw: -1.9710903850584545}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04896103307022801
        size_b: 0.055733791998893265
        thickness: 0.015554697171414524
        pose: {x: -0.07699319063072861, y: 0.03695891293203443, yaw: -0.7142430969518792}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07403329737223979
        size_b: 0.07521587649854665
        thickness: 0.012733531272221241
        pose: {x: 0.1374809112263092, y: -0.048051789988410365, yaw: -0.23552120400412413}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04647061087901544
        size_b: 0.05662877964649066
        thickness: 0.014891043415210619
        pose: {x: 0.15084210704008003, y: 0.04200694213203798, yaw: -1.7605117387438747}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09728628988151772
        size_b: 0.08349213204480051
        thickness: 0.01910028853574369
        pose: {x: 0.06312119701350635, y: -0.08333291543565144, yaw: 1.9519049179892676}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04261717565589569
        size_b: 0.060676584053868596
        thickness: 0.018245024634200996
        pose: {x: 0.080866073842665, y: 0.09327465982642902, yaw: -2.6265021507380317}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07291300362817663
        size_b: 0.06300368028945123
        thickness: 0.017547994129300734
        pose: {x: -0.09573457864023661, y: -0.020895751779551483, yaw: -2.874633409685458}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.061276623394163385
        size_b: 0.04157410863866799
        thickness: 0.01667837602989685
        pose: {x: 0.14858141724024784, y: 0.027376672762531945, yaw: -0.7508464273142912}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0543241091949976
        size_b: 0.07006137283241176
        thickness: 0.016416127889210347
        pose: {x: 0.11936904045773447, y: -0.09817119453438228, yaw: 1.2026630840739223}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08491207875612392
        size_b: 0.05057026514277682
        thickness: 0.013792441603955385
        pose: {x: 0.0859145681436744, y: -0.012975445170412936, yaw: -1.604676993440061}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09626623436250437
        size_b: 0.048599085948053955
        thickness: 0.012843959642168223
        pose: {x: -0.09133810201346618, y: -0.03650614417672063, yaw: 0.5574322822827296}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05946695206627624
        size_b: 0.08678433518501084
        thickness: 0.0192105589657581
        pose: {x: 0.10997379347029354, y: 0.10381146741665212, yaw: -1.6561430819490979}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0975911496272349
        size_b: 0.04997910369490762
        thickness: 0.011944681938860353
        pose: {x: 0.015372421001963565, y: -0.031651585076342595, yaw: 1.9248957552432024}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08458870066497795
        size_b: 0.09580954911481383
        thickness: 0.014327202524295705
        pose: {x: -0.12579939989814945, y: 0.0703171739459598, yaw: 1.8829060096992416}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.062425565015051115
        size_b: 0.07387715236100928
        thickness: 0.019827274626083566
        pose: {x: -0.126930830101135, y: -0.10891781916216, yaw: 2.774489078743029}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.061297889535143715
        size_b: 0.05617469342158621
        thickness: 0.01590416673958395
        pose: {x: -0.14099797697024574, y: -0.07034874433290794, yaw: -1.9686729756893009}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07866599481120061
        size_b: 0.08179322879059882
        thickness: 0.012796752286657867
        pose: {x: 0.049444008902951225, y: -0.07231204539545706, yaw: -2.8024290377017866}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0801584261302021
        size_b: 0.052796845456692866
        thickness: 0.014123256457172356
        pose: {x: -0.05288202575155185, y: -0.03569487918880122, yaw: 1.629835695493151}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06343817895843949
        size_b: 0.09301206301765774
        thickness: 0.019657712073002983
        pose: {x: 0.032437524660954786, y: 0.04896424111246997, yaw: 1.2980414624199437}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05634831751991929
        size_b: 0.08662404918714178
        thickness: 0.014164190884379299
        pose: {x: 0.07517853019363399, y: -0.09372569580680337, yaw: -1.2564126986496722}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06611207995473749
        size_b: 0.06865285122690624
        thickness: 0.018986070224018464
        pose: {x: -0.07583037434356005, y: 0.03503849379417187, yaw: 1.6597627344790746}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05233612229785375
        size_b: 0.04048488752270429
        thickness: 0.010007307492831113
        pose: {x: -0.05272789684148679, y: 0.021568534972325387, yaw: 2.021174459031781}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08563781381418278
        size_b: 0.050182395301651
        thickness: 0.012538753005375155
        pose: {x: 0.0784965536058985, y: -0.005545703758394055, yaw: -2.517043373341208}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08755244646504887
        size_b: 0.09430903051712772
        thickness: 0.017256183283684917
        pose: {x: -0.021951889921603962, y: -0.05406170394792731, yaw: 0.426502195711572}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05696739094158708
        size_b: 0.09274342814727934
        thickness: 0.01738023190924816
        pose: {x: 0.020007177590053826, y: 0.07852638928979161, yaw: 0.413468684940149}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06370286073968132
        size_b: 0.05847342178276299
        thickness: 0.016735728361488705
        pose: {x: 0.06970668310899117, y: -0.07716822533850164, yaw: 2.1090453892706043}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05304962208883252
        size_b: 0.06666328389445465
        thickness: 0.014734557699235172
        pose: {x: -0.13263857163537546, y: 0.0028506180734437503, yaw: -1.821930229951473}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09771146258166008
        size_b: 0.07612252203466667
        thickness: 0.016920135819687897
        pose: {x: -0.04428638580207658, y: -0.06600960906938243, yaw: -0.8611249886140353}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09778360911637878
        size_b: 0.05965356467241629
        thickness: 0.011931638656432288
        pose: {x: -0.0755258664661174, y: 0.06874022517490302, yaw: 0.6323972548899714}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06467108037477723
        size_b: 0.05268555532497498
        thickness: 0.01584943841839144
        pose: {x: 0.05371429127004601, y: 0.01920685035343353, yaw: -0.7568079531066707}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07227443852482245
        size_b: 0.05958578309976594
        thickness: 0.013225857447547697
        pose: {x: 0.03695895334845761, y: -0.06908320153599076, yaw: 1.986047254260324}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.057528973740450816
        size_b: 0.040328917086037135
        thickness: 0.014540812673307944
        pose: {x: 0.14614555538401017, y: 0.06988560579926753, yaw: -2.1569670023956946}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04610639230016413
        size_b: 0.09933545107831124
        thickness: 0.011285628420091516
        pose: {x: -0.05581578242336904, y: -0.053709223962197086, yaw: -0.11316884919423931}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07524724610169295
        size_b: 0.07423363132364233
        thickness: 0.010976573442191214
        pose: {x: 0.07668278006658133, y: -0.008641802248430197, yaw: -2.6462720139209037}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07162299605787642
        size_b: 0.06186745705535432
        thickness: 0.019552623748712923
        pose: {x: -0.03319488532550935, y: 0.06409983413576595, yaw: -3.0026841981500776}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08725279567042518
        size_b: 0.08957998606526792
        thickness: 0.01197960443521471
        pose: {x: -0.12737127330035736, y: -0.08078333561769743, yaw: -1.5819484937492638}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04049220440082152
        size_b: 0.06073260223635165
        thickness: 0.013053102956800785
        pose: {x: 0.025233789211193708, y: 0.04689881232553261, yaw: -0.315224820443496}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06484032096235545
        size_b: 0.08873090430658656
        thickness: 0.01948935972644892
        pose: {x: -0.06020886633164002, y: -0.055929183364988935, yaw: -0.883865714006387}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.061004260732664656
        size_b: 0.09107196498388408
        thickness: 0.01581483965250192
        pose: {x: -0.05785996998692905, y: 0.05602466621067195, yaw: 2.522377574049445}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07703484801579344
        size_b: 0.05058672940379021
        thickness: 0.018293321641046224
        pose: {x: 0.13311633888962923, y: -0.0238063420472006, yaw: -1.9310288569977063}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05963947034163475
        size_b: 0.09898239343587073
        thickness: 0.010466786823356921
        pose: {x: 0.029305842255463593, y: 0.10863840183356391, yaw: 3.058563178400002}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0672031114455105
        size_b: 0.08738336626675042
        thickness: 0.016048969456498568
        pose: {x: 0.13729055998167908, y: -0.09906197767423991, yaw: 0.46205385312087666}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06523020805595578
        size_b: 0.0443561550877734
        thickness: 0.017103464948388908
        pose: {x: -0.12361231269708298, y: -0.06609491496404622, yaw: -1.3400063421087818}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.080558811114967
        size_b: 0.043430751028652466
        thickness: 0.012853765547812757
        pose: {x: -0.021913165694450704, y: 0.06160601958603831, yaw: -0.6111521490328311}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07549637413395013
        size_b: 0.09540720273920633
        thickness: 0.01744079187924659
        pose: {x: 0.13985204621584033, y: 0.01833577486060417, yaw: -0.8788746276917982}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06405797767179863
        size_b: 0.09863768032594901
        thickness: 0.018721788140021497
        pose: {x: 0.0905921454680085, y: 0.07068876589089393, yaw: 0.2539478307750822}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09379133185118166
        size_b: 0.05503761121759981
        thickness: 0.016319172334772904
        pose: {x: -0.09525196956183661, y: -0.08312392654163137, yaw: -2.168991776844437}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05098819506129791
        size_b: 0.05270687412354186
        thickness: 0.012352158021569335
        pose: {x: -0.019912733561081003, y: 0.07305487633413074, yaw: 0.6650283445461183}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05187699694226349
        size_b: 0.07830373741964086
        thickness: 0.019239100284581284
        pose: {x: -0.15297467236494705, y: 0.05352288018140047, yaw: 1.6349001546949218}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0941877137793546
        size_b: 0.08893596382381311
        thickness: 0.010310144741215837
        pose: {x: -0.003758337416180507, y: -0.05782101360066824, yaw: -0.473855313212153}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08477427796441726
        size_b: 0.09208937461044944
        thickness: 0.018914157719952508
        pose: {x: 0.04644398157550378, y: 0.015756437601229828, yaw: -2.7802030277619525}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0857926136194618
        size_b: 0.06626974014519454
        thickness: 0.011702353922311635
        pose: {x: -0.06034670540901442, y: 0.030725749121532336, yaw: -2.3602138061770814}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05087539901012017
        size_b: 0.08925817914736137
        thickness: 0.010216174096617054
        pose: {x: -0.1413568763503234, y: 0.09245955344565185, yaw: 0.4965180117999717}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07699344154857213
        size_b: 0.09869799744245736
        thickness: 0.017029480478915327
        pose: {x: 0.07596078574120699, y: -0.036413419218536885, yaw: -2.7843813204006906}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08310848002587791
        size_b: 0.06618369348394317
        thickness: 0.010873018153851027
        pose: {x: -0.10800224654573683, y: 0.026336152885923114, yaw: -1.9664079641398369}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06734058414279119
        size_b: 0.08783677226929132
        thickness: 0.01673078024015212
        pose: {x: 0.07781200300219546, y: -0.06485625216794635, yaw: 2.3913915845779856}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09090803412162099
        size_b: 0.05039335631779577
        thickness: 0.012730490256552185
        pose: {x: 0.006676448526959311, y: 0.07531924330756376, yaw: -2.4840910801330405}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04330814552264116
        size_b: 0.09560077096087044
        thickness: 0.013651955483014627
        pose: {x: 0.01801616390961533, y: -0.07406155673535107, yaw: 2.118221866108918}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08981117123350546
        size_b: 0.09034868518266198
        thickness: 0.01758600732820493
        pose: {x: 0.08047314929258562, y: 0.01644833523482428, yaw: 2.8038063637671122}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04599392318247552
        size_b: 0.0720383896507644
        thickness: 0.016717898022213035
        pose: {x: -0.10312325416985853, y: -0.07753433867899134, yaw: -1.9380524469675806}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.058592907717267315
        size_b: 0.062490623898167716
        thickness: 0.01599159020285465
        pose: {x: 0.09443765741936191, y: 0.040807308689034566, yaw: -0.6554708010908388}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07836469393407039
        size_b: 0.08370442566270896
        thickness: 0.013089969117444903
        pose: {x: -0.03429224054344565, y: -0.089240610221367, yaw: -1.4219678186206113}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04364591028119982
        size_b: 0.056481808252203586
        thickness: 0.016587787522598076
        pose: {x: -0.09690287042929314, y: 0.05317998859878659, yaw: 3.072965975335178}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0740072257373314
        size_b: 0.0688257849809448
        thickness: 0.011912589085990558
        pose: {x: 0.06346481742161089, y: 0.07946289692315442, yaw: -1.5816955440844966}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07130043013175627
        size_b: 0.040273427220938775
        thickness: 0.015558385969524748
        pose: {x: -0.027431138326829252, y: -0.01411580663613668, yaw: -2.7121799525036048}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05122316941831665
        size_b: 0.0655161136866332
        thickness: 0.013224873408816505
        pose: {x: -0.012601942390861515, y: -0.10260321283837226, yaw: 0.30364662809193765}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05838734306111175
        size_b: 0.06751354327811582
        thickness: 0.0187125933348991
        pose: {x: 0.05836517748600484, y: 0.10516962721210657, yaw: -0.5872412987854045}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06088215753796801
        size_b: 0.042764650843349995
        thickness: 0.019376898548981947
        pose: {x: 0.12007079978084281, y: -0.10335537528081673, yaw: -0.5998527948738146}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09513978362319792
        size_b: 0.057786413966274854
        thickness: 0.01462830166196405
        pose: {x: 0.0387260637540954, y: 0.03300353188252214, yaw: 1.2029611736959067}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09857604619482022
        size_b: 0.043687692598304954
        thickness: 0.015431414684219616
        pose: {x: 0.09854893869795592, y: 0.059117756865347426, yaw: -0.6753008850090487}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08198497324255427
        size_b: 0.05209118047602533
        thickness: 0.016367811259323167
        pose: {x: -0.04144800945634075, y: 0.02618595172027774, yaw: -1.1784040274932814}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0820538958541817
        size_b: 0.042230463272886834
        thickness: 0.013368516922301501
        pose: {x: 0.09323526391394418, y: -0.05610688330777436, yaw: -1.007607259172215}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09013461465739442
        size_b: 0.07376584582407963
        thickness: 0.016978579102278533
        pose: {x: 0.12857123888434321, y: 0.05113226759905504, yaw: -1.3946686020153345}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0872595605870279
        size_b: 0.08526724028374807
        thickness: 0.015631676175942896
        pose: {x: 0.03278087139045835, y: -0.08504147003301868, yaw: -2.6840666794229056}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04729667999069448
        size_b: 0.09655128756874153
        thickness: 0.017865146299368657
        pose: {x: -0.09024037128378334, y: -0.027290272748303077, yaw: -2.4998021511414454}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09582694680515552
        size_b: 0.057594854943046295
        thickness: 0.011803931701149415
        pose: {x: 0.09688311244841283, y: 0.03716372197075843, yaw: -3.0381479230614983}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04468254339458711
        size_b: 0.08653613097530519
        thickness: 0.017835517508974594
        pose: {x: -0.050289522932652236, y: -0.08381017669152635, yaw: 0.9430628542468158}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08261288669517321
        size_b: 0.05172369327531542
        thickness: 0.013092376432076693
        pose: {x: 0.07681816657620441, y: -0.06093141383365816, yaw: 1.512699623100465}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05700954789195302
        size_b: 0.09657008220277119
        thickness: 0.014061442854110828
        pose: {x: 0.08721922181390249, y: 0.01184602379954372, yaw: -1.461638428556093}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07096086613626065
        size_b: 0.07253625300898053
        thickness: 0.01758525545473203
        pose: {x: -0.02753985886595281, y: 0.049508752925536914, yaw: -1.4130678838271928}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07258103642749056
        size_b: 0.07604906822332563
        thickness: 0.017324882382945647
        pose: {x: 0.06830898957609266, y: -0.07204696047700673, yaw: 1.3445351407256556}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05466953441818828
        size_b: 0.06160583589315157
        thickness: 0.01963022556950455
        pose: {x: -0.13444674281723035, y: -0.09697242027026988, yaw: 1.837616741923222}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05892932794676885
        size_b: 0.052951149063402245
        thickness: 0.016858931300772734
        pose: {x: -0.12782130646135828, y: 0.09160165090678263, yaw: 0.2024096828351758}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08306572916048464
        size_b: 0.09688818663783218
        thickness: 0.010259171804361875
        pose: {x: -0.011142961814619046, y: -0.012633139248364511, yaw: 2.6229927137184648}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06867235082526392
        size_b: 0.07034676591516971
        thickness: 0.011058426667524124
        pose: {x: 0.087228468778309, y: 0.018865985143024594, yaw: -0.3555073137940772}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.040188664076763095
        size_b: 0.07327810296112691
        thickness: 0.012491473629697582
        pose: {x: 0.1311894257734227, y: 0.1054254109181228, yaw: 1.4998221828145564}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0886041598025763
        size_b: 0.06177878839312108
        thickness: 0.017838424041565534
        pose: {x: -0.1287465332929999, y: 0.09025609217790118, yaw: 0.3782957657102388}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07456062819786141
        size_b: 0.06005597420655022
        thickness: 0.015923665783454603
        pose: {x: -0.005682404373329758, y: -0.047705210051311064, yaw: 2.262525771535092}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09422663988278174
        size_b: 0.09278734979335235
        thickness: 0.011846037942344536
        pose: {x: 0.05097009139263525, y: 0.10055109535805315, yaw: -2.920075638094796}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053079027196294926
        size_b: 0.04588483353612008
        thickness: 0.019762468565355393
        pose: {x: -0.10806926147041196, y: -0.04883036091094976, yaw: -0.36264329743336043}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07686288203300184
        size_b: 0.08888769778229139
        thickness: 0.019772115597666354
        pose: {x: -0.04740461806285709, y: 0.09260723547530356, yaw: -1.534648958180309}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08619852112655353
        size_b: 0.07121216122821078
        thickness: 0.014450840082234635
        pose: {x: 0.10456992846241928, y: 0.0022715959462643875, yaw: 2.558449125122138}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05083241981800949
        size_b: 0.08578015371264328
        thickness: 0.019901771501136742
        pose: {x: -0.021161832990592128, y: -0.030373078932302622, yaw: -2.08621134057745}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05886352840447516
        size_b: 0.09147071777705881
        thickness: 0.010249447299110617
        pose: {x: 0.1443922682541888, y: 0.10366490454739372, yaw: -1.1324843979659343}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05559687889485561
        size_b: 0.0488627681310035
        thickness: 0.014785682770671556
        pose: {x: 0.091981341839702, y: -0.08271423083195004, yaw: -1.5418283414914975}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0571976057974453
        size_b: 0.050772423611799594
        thickness: 0.019673845128386568
        pose: {x: 0.14716625045373624, y: -0.10403115640902637, yaw: 2.3184179102066507}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08412330916511532
        size_b: 0.05559333917496658
        thickness: 0.017443929434517474
        pose: {x: -0.0336397106565082, y: 0.046688917280772874, yaw: 2.3382233278178406}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04347719105281926
        size_b: 0.06571405734086626
        thickness: 0.014463842444759902
        pose: {x: 0.1452881491125075, y: -0.11215548945695433, yaw: -0.11971812677420735}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07333844576559695
        size_b: 0.06400717779212861
        thickness: 0.018440243053543012
        pose: {x: 0.07249571819563508, y: 0.0971956686611038, yaw: 1.7754996521011401}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05912130593051127
        size_b: 0.09801765579421762
        thickness: 0.018459867017811514
        pose: {x: -0.01714222311145086, y: 0.005744886258532533, yaw: -1.599913102455846}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0819335624129301
        size_b: 0.09588874582787363
        thickness: 0.01657151778334882
        pose: {x: 0.018406956640491356, y: 0.08092964817555867, yaw: 1.4455017396806529}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05547178810538022
        size_b: 0.058118171110011226
        thickness: 0.014279341872331156
        pose: {x: -0.06436406332300557, y: 0.06553191457350932, yaw: 0.2879941626981206}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08810730784959084
        size_b: 0.07595115304393768
        thickness: 0.016366505788183765
        pose: {x: 0.10039543031653322, y: 0.06490754837921592, yaw: 0.5548807520232311}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06133469739903068
        size_b: 0.04195493601919158
        thickness: 0.01995941803096987
        pose: {x: -0.03307227850836228, y: 0.05793679799018717, yaw: -0.21201684657612274}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05307559428086597
        size_b: 0.0839917858722313
        thickness: 0.016853979450305378
        pose: {x: 0.08340810940709134, y: -0.06420602714045334, yaw: -2.7478778822493366}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.050596905002424315
        size_b: 0.05490485273867062
        thickness: 0.012004864126284072
        pose: {x: 0.020997601289926365, y: -0.009018434882920673, yaw: 2.5450063831564034}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054675975123175326
        size_b: 0.09534561594657923
        thickness: 0.016289699076545025
        pose: {x: 0.004524289571993911, y: -0.07129151111307587, yaw: 1.5742426016433004}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0535318593993086
        size_b: 0.07713549407900946
        thickness: 0.019444031698926115
        pose: {x: 0.023614738665848067, y: 0.08663454715655342, yaw: 1.7479717016300453}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06306068972869386
        size_b: 0.08237805541579485
        thickness: 0.011410304773564752
        pose: {x: -0.13116548827012553, y: -0.014172891042271596, yaw: -0.3521340094346619}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04419191912587363
        size_b: 0.08320897091973653
        thickness: 0.011369809949579477
        pose: {x: 0.016874530774832197, y: -0.08107122190614632, yaw: 0.36195385812600245}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04223202080425375
        size_b: 0.05411442720037275
        thickness: 0.013960298789209277
        pose: {x: 0.051789987790049424, y: -0.030631844688113585, yaw: 1.648192212502308}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0774032430751625
        size_b: 0.07049137527694609
        thickness: 0.015680288865990964
        pose: {x: 0.05214638946803671, y: -0.061282119800847135, yaw: -1.4269791165512893}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08017967641314569
        size_b: 0.046315611731885635
        thickness: 0.011963358961061139
        pose: {x: 0.07303002727201366, y: 0.04167760930666756, yaw: -2.3416993448442125}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09032931382649606
        size_b: 0.08295409530153491
        thickness: 0.014135226745080887
        pose: {x: -0.1345974975930224, y: 0.043256288803513954, yaw: -1.6018390248653946}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06292248926150779
        size_b: 0.046364498482317135
        thickness: 0.012634743247616096
        pose: {x: 0.13448818848727082, y: -0.011671347075149413, yaw: 1.6465721352902172}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06494294650617397
        size_b: 0.09835348781693959
        thickness: 0.010749157848343679
        pose: {x: -0.07322722335588742, y: -0.02059110552277671, yaw: 1.1100155368268494}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.046582195706211714
        size_b: 0.06151473240819731
        thickness: 0.011856811452198112
        pose: {x: -0.011091927316460942, y: -0.06179455951569228, yaw: -0.7336168610094842}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07000326336950438
        size_b: 0.054689869947998154
        thickness: 0.0158093956133106
        pose: {x: 0.1309739936504646, y: 0.010220450742261744, yaw: 0.3498159576092146}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05966655432323855
        size_b: 0.05310101476627828
        thickness: 0.014144366546171818
        pose: {x: -0.04308629239065881, y: -0.03164762657515535, yaw: -0.7230305084828803}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04315304542079995
        size_b: 0.07693685269169606
        thickness: 0.011636644367730022
        pose: {x: -0.05353920877224988, y: 0.09900188228223408, yaw: -1.9159911266234975}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09398854176991546
        size_b: 0.08666614868608231
        thickness: 0.018283388770863676
        pose: {x: -0.11252247527713781, y: -0.04263106502746564, yaw: 0.10940724810511382}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.056125468400871875
        size_b: 0.07494986272576329
        thickness: 0.016571202049100266
        pose: {x: 0.12265429003991593, y: -0.09275061017310679, yaw: -0.8131282066959811}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.055447016534234325
        size_b: 0.06839117107083281
        thickness: 0.01753423032039523
        pose: {x: -0.14568408225742682, y: 0.06997493531206969, yaw: 2.4021434215363717}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05518028857059941
        size_b: 0.065467534493877
        thickness: 0.011201432319131217
        pose: {x: 0.12876575760985162, y: 0.0510593254135355, yaw: 1.4640704841293735}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05854500566651809
        size_b: 0.07826017382709984
        thickness: 0.016189380351152197
        pose: {x: 0.03042456695626941, y: 0.06044072122738231, yaw: -1.073707119514265}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09020141270600879
        size_b: 0.08244048454436892
        thickness: 0.012762413250383672
        pose: {x: 0.07863636897528012, y: -0.08756558269920886, yaw: -2.0862006814822482}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04920383765847717
        size_b: 0.07638176242534775
        thickness: 0.017348752293188923
        pose: {x: -0.10149444343336796, y: 0.04555011815023732, yaw: 1.4233341216834763}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05907224359897878
        size_b: 0.07286516536143284
        thickness: 0.010926615124991277
        pose: {x: -0.117829865977089, y: -0.09829767509485987, yaw: -1.7621089547936777}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08982909698046067
        size_b: 0.08409403775866096
        thickness: 0.01964897915422585
        pose: {x: 0.13042699992227788, y: -0.008966119262474509, yaw: -1.0922651824829308}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04498886107368613
        size_b: 0.09862142683098563
        thickness: 0.014720616830874288
        pose: {x: 0.0042130061000695, y: -0.06609507490925413, yaw: -1.9699837043193114}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.052097496136932736
        size_b: 0.05851961935212312
        thickness: 0.0167534663547772
        pose: {x: 0.1160175941461559, y: 0.052096856710123124, yaw: 2.3485185230305863}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.056103345340300925
        size_b: 0.09329401385938582
        thickness: 0.015247719139001623
        pose: {x: 0.07687748185283536, y: -0.046062515212956914, yaw: 0.9660428748460221}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.057581272967244405
        size_b: 0.08869202776504029
        thickness: 0.015524332455661564
        pose: {x: 0.11560004382122399, y: -0.11092678096600361, yaw: -2.406754773259522}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08118850546296236
        size_b: 0.08759267402359046
        thickness: 0.01540520652981437
        pose: {x: 0.04002658965287165, y: -0.0554336113492344, yaw: -2.6784437492704583}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05312973347472554
        size_b: 0.04287988527802504
        thickness: 0.013989377759540539
        pose: {x: -0.08272450578577664, y: 0.0756789651930864, yaw: -1.2190317767402288}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0807902068118592
        size_b: 0.04876658677122168
        thickness: 0.015935383355763954
        pose: {x: -0.03543934536910276, y: -0.0011309100449693188, yaw: -2.388729715374376}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04500396313885017
        size_b: 0.09859920376611671
        thickness: 0.018651518185989473
        pose: {x: -0.06749614623877867, y: 0.09993808358678527, yaw: 1.7826586514005474}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05702625400062547
        size_b: 0.08534138717491402
        thickness: 0.011425644988888997
        pose: {x: 0.1114861830333169, y: 0.02714061072200144, yaw: -0.3033012894890361}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06946672084285375
        size_b: 0.0631197194049745
        thickness: 0.016138449578899327
        pose: {x: 0.08692493502480617, y: -0.03528972316832922, yaw: -2.1363304507469767}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04107495606837902
        size_b: 0.07190270772329233
        thickness: 0.01517296227125162
        pose: {x: -0.11696898328132112, y: 0.051150109867794585, yaw: -0.2490031568160389}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05538378850369415
        size_b: 0.08794064033829921
        thickness: 0.019260705266214557
        pose: {x: 0.03241932571367026, y: 0.023656459853747258, yaw: 1.200997200638275}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08095307507395547
        size_b: 0.05359324607974828
        thickness: 0.01703031814634843
        pose: {x: 0.08599304251019471, y: 0.05538165037121706, yaw: -2.982512757552243}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.061532616062498685
        size_b: 0.05113023073145396
        thickness: 0.01211381669774671
        pose: {x: 0.021392963327669656, y: 0.029277274101993572, yaw: 2.5287930269461807}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06434995257434241
        size_b: 0.07283357543112735
        thickness: 0.012911197288433974
        pose: {x: -0.09887721925360744, y: -0.005203765745690037, yaw: -2.7514545217799733}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05691119619025839
        size_b: 0.06998612706671099
        thickness: 0.016474246242928044
        pose: {x: 0.11271620470421914, y: -0.07134788174177195, yaw: 2.1144226282460163}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07070488008784928
        size_b: 0.06310702843354614
        thickness: 0.011371215385538373
        pose: {x: -0.04052348951390533, y: 0.09568511636474641, yaw: 2.5888454385138697}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0812194832641005
        size_b: 0.07874489124784134
        thickness: 0.019190348907164347
        pose: {x: -0.03894201132688205, y: 0.015555881473988759, yaw: 1.3426390266212858}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07826971985665913
        size_b: 0.045096779195609504
        thickness: 0.018437553198279034
        pose: {x: -0.07586892195504866, y: -0.0018328334790706502, yaw: -2.6940994465144765}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09068458120671738
        size_b: 0.09058440293327374
        thickness: 0.010170919973485288
        pose: {x: 0.04055107171730585, y: -0.004783953601722735, yaw: 1.8910654434692233}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08438527532340358
        size_b: 0.0978213110536201
        thickness: 0.016745285832305352
        pose: {x: -0.09952360997443717, y: 0.06019541553706509, yaw: -0.9488366068757141}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08214646941546126
        size_b: 0.08024438018007632
        thickness: 0.0116304524106649
        pose: {x: -0.04871308718078765, y: 0.0727021116905027, yaw: -1.694577154507856}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05132932936497944
        size_b: 0.04061770000791112
        thickness: 0.01171172834551262
        pose: {x: 0.07311760773432616, y: 0.10129603145102392, yaw: 0.3808210249829109}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09995210656186737
        size_b: 0.09470900027796292
        thickness: 0.013630922189271403
        pose: {x: 0.1107659182948004, y: -0.07203475970676766, yaw: 2.2710623279842492}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04656649823900607
        size_b: 0.0936265875573007
        thickness: 0.01764520234011672
        pose: {x: -0.10961756701587193, y: -0.05197347987540184, yaw: -0.5537860655890441}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08282469395433686
        size_b: 0.05695290643027464
        thickness: 0.012229322244046006
        pose: {x: 0.020093712227072513, y: 0.022099695887565274, yaw: 2.537599411710289}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.054270746888747765
        size_b: 0.07204189527814302
        thickness: 0.015364223412351703
        pose: {x: 0.09527825598182457, y: 0.09370235563490553, yaw: -0.2475042224534385}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06264023938541137
        size_b: 0.041324455380858056
        thickness: 0.018878104095044403
        pose: {x: -0.13757615289956207, y: -0.06163861379987927, yaw: 2.3190999521262903}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06630726685546522
        size_b: 0.04975711039930215
        thickness: 0.01150518890490847
        pose: {x: -0.06851844574367377, y: 0.012257240895763716, yaw: -1.934739314756187}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06395839988855344
        size_b: 0.08770027315172288
        thickness: 0.016750143503557424
        pose: {x: 0.04633764644672403, y: -0.08465562418865, yaw: -2.0679440313930617}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0819018280693784
        size_b: 0.0635935020253489
        thickness: 0.01340066700902365
        pose: {x: -0.04198229752299279, y: -0.09868154105663399, yaw: -1.6692222709802598}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07010283962518904
        size_b: 0.08642078993002054
        thickness: 0.010373586886077087
        pose: {x: -0.10284830361226434, y: 0.07473337093032922, yaw: -0.22026192755269092}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07849665606497175
        size_b: 0.0706432042026039
        thickness: 0.010972599956196087
        pose: {x: 0.07301133346706104, y: 0.054455236288824066, yaw: -2.5581299955557446}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06217130080286139
        size_b: 0.0690928174923038
        thickness: 0.01938778087545605
        pose: {x: -0.11732041239676147, y: -0.07655606087722909, yaw: 1.9888146126031172}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04116893876074949
        size_b: 0.06795790373757729
        thickness: 0.016852259109923357
        pose: {x: -0.07292992582573787, y: -0.017228352793119392, yaw: -0.8803619549790151}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04446382894751081
        size_b: 0.06648670885766875
        thickness: 0.014440172248242504
        pose: {x: 0.051903527649234255, y: -0.060190150700856856, yaw: 0.5759368374000804}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0660236328922829
        size_b: 0.0983984632248134
        thickness: 0.01183685521687822
        pose: {x: 0.0057518063319305646, y: 0.10052236555858107, yaw: -1.7775245350042825}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08315796588552303
        size_b: 0.042375045124437516
        thickness: 0.010261852082253815
        pose: {x: 0.06840512513103292, y: -0.045972924431833526, yaw: 0.33175551687679006}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09754656638743991
        size_b: 0.04955209088999435
        thickness: 0.01995754555924679
        pose: {x: -0.08186394132618179, y: -0.028468615320041343, yaw: 0.7788281648697231}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.061619031617465125
        size_b: 0.09258762556335512
        thickness: 0.011771059667367977
        pose: {x: 0.08761404580472018, y: 0.07857182038841212, yaw: -1.7979746554259421}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09058776041648828
        size_b: 0.044110890126957736
        thickness: 0.01481278990448016
        pose: {x: 0.11047244141813459, y: -0.1098676090397334, yaw: 0.06192364392849958}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04627909146744007
        size_b: 0.054639162775241855
        thickness: 0.01656181260192372
        pose: {x: 0.037794189200275524, y: -0.03593075856102461, yaw: -2.887460716467342}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04884232525394745
        size_b: 0.07914156188605723
        thickness: 0.014713741510347163
        pose: {x: -0.11883710072327476, y: 0.06935235424948755, yaw: -2.7253779917155034}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0773761612999295
        size_b: 0.04006180364680151
        thickness: 0.019324149484777224
        pose: {x: 0.11122063755717118, y: -0.010611546815650602, yaw: 0.33407524517340015}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08927121712387848
        size_b: 0.04214469804544232
        thickness: 0.014358160921175648
        pose: {x: -0.07880629416356356, y: -0.045406641026119465, yaw: -0.3247176659825861}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0676138961340572
        size_b: 0.04737380889112895
        thickness: 0.019930917061215553
        pose: {x: -0.0328023696692607, y: -0.0007901146481862908, yaw: -1.161543110161294}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0847083021361853
        size_b: 0.06752275799423443
        thickness: 0.017423021842912466
        pose: {x: 0.05572377697378031, y: 0.08876017048037402, yaw: -2.4906016236062634}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0766737193770882
        size_b: 0.06758110856004539
        thickness: 0.017473410992789103
        pose: {x: 0.13665914077984845, y: 0.06791181708434588, yaw: -2.0605742158319416}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09563802328492993
        size_b: 0.044156579391583885
        thickness: 0.012014487995206755
        pose: {x: 0.1289401921609176, y: 0.05071126949199417, yaw: 1.8195644058304117}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08864373899347237
        size_b: 0.048930042733221255
        thickness: 0.01451335242138974
        pose: {x: 0.020419620679344525, y: 0.021373594984581107, yaw: -2.5026648658031645}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051791222708605505
        size_b: 0.057665174325858576
        thickness: 0.015823211403791778
        pose: {x: -0.0421520696091868, y: -0.0817478355823957, yaw: 0.3792302052949337}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05708451792748646
        size_b: 0.0959692816489862
        thickness: 0.011555973916315897
        pose: {x: 0.05545619578989519, y: -0.002200933808120503, yaw: 2.826081235730598}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04112720306866666
        size_b: 0.07346650439566743
        thickness: 0.013726747568585933
        pose: {x: 0.056743016139167435, y: 0.056641562751212515, yaw: -2.1833605059442984}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04775000893209913
        size_b: 0.06679128083290159
        thickness: 0.012764591035569893
        pose: {x: -0.07934764091464128, y: -0.0037393854212793842, yaw: -0.5485242006665043}
        target: true
        density: 700.0
