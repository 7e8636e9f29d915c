suite: r9
version: 1
seed: 1009
generator: "make_suites v1: random_scene(n_objects=9, n_targets=3, shapes=default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07064562075898013
        size_b: 0.04129233628840807
        thickness: 0.01267913628406667
        pose: {x: -0.14557949916760826, y: 0.10065829898853276, yaw: 0.5202525991715721}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05572462198281059
        size_b: 0.05599865527938692
        thickness: 0.015931062585727747
        pose: {x: 0.0895497962174753, y: 0.026288438223048022, yaw: 2.004238455627986}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09608362767891915
        size_b: 0.049547588016504884
        thickness: 0.011202170190217757
        pose: {x: -0.09445701753514385, y: 0.05752545299245446, yaw: 2.983089401221462}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08025699986778813
        size_b: 0.0490827350496154
        thickness: 0.018719462665679712
        pose: {x: 0.03918757470337453, y: -0.09225479494030223, yaw: -2.9565207468697547}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08753522770870986
        size_b: 0.0403751479481928
        thickness: 0.012172472921341063
        pose: {x: -0.006267944735790204, y: -0.031230761712831234, yaw: -1.7541360158918202}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057515394048304636
        size_b: 0.042501540804172296
        thickness: 0.017031462516376904
        pose: {x: -0.1368493216212436, y: -0.0545164348780824, yaw: -2.2060772864194003}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0890275172369324
        size_b: 0.047043391621604355
        thickness: 0.015589704157836538
        pose: {x: -0.06940055449787771, y: -0.017389309862490487, yaw: -0.7458325341875645}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0608442829321238
        size_b: 0.048686487893301614
        thickness: 0.019064098360845695
        pose: {x: 0.012804632211511735, y: 0.06058951982371197, yaw: -2.9058061629741125}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09846674240205097
        size_b: 0.04607063713414302
        thickness: 0.01541385619882937
        pose: {x: 0.104358565441286, y: -0.072797108210582, yaw: 2.747785259961489}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05015397332048763
        size_b: 0.07838824173655377
        thickness: 0.016762133906005172
        pose: {x: -0.11882617252070753, y: -0.09404813858214815, yaw: -0.5400687026801756}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.058201331159346684
        size_b: 0.055445996410517825
        thickness: 0.011794085614333781
        pose: {x: -0.06710031805055153, y: 0.01767843253497664, yaw: 0.22442604302937452}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07172086462624337
        size_b: 0.09577970798842081
        thickness: 0.012915986242214642
        pose: {x: 0.040305142944988936, y: -0.02599631294882203, yaw: -1.873269330249918}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0760894222534402
        size_b: 0.07867578927071467
        thickness: 0.010461557980025779
        pose: {x: -0.012190389515720351, y: -0.0982962423116422, yaw: -2.24677994294903}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06755860406634713
        size_b: 0.04208201906115981
        thickness: 0.012687533480643446
        pose: {x: -0.05489032932810872, y: -0.03403502331299671, yaw: -3.0762772699988643}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.062005090409838814
        size_b: 0.05275190513471763
        thickness: 0.013705472355093267
        pose: {x: 0.12755535194557763, y: 0.09170972037813932, yaw: 2.6472628715938056}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05887460252651668
        size_b: 0.06415063454713467
        thickness: 0.01781562221499375
        pose: {x: 0.10517841892102012, y: 0.006740598157882277, yaw: 0.8964544667126235}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0462189286112087
        size_b: 0.05315179702802218
        thickness: 0.012638136766116713
        pose: {x: 0.09219959878758269, y: -0.09864043229845214, yaw: -2.2763215050353787}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08518406226105193
        size_b: 0.08324846179887
        thickness: 0.012091318993220294
        pose: {x: -0.12991962198708445, y: 0.021869088614085985, yaw: -0.6017084321671269}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08802587827549614
        size_b: 0.04117958087723396
        thickness: 0.011310586816606067
        pose: {x: -0.10173517731834936, y: 0.034076799197635815, yaw: 1.4231792390060072}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08018517257404753
        size_b: 0.08566093500527802
        thickness: 0.015929578364272792
        pose: {x: 0.09269574865820421, y: 0.07254311377180639, yaw: -0.9368405780114992}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05239732564933406
        size_b: 0.0735066172953194
        thickness: 0.01203043175523521
        pose: {x: -0.017920279176622866, y: -0.1013178315531228, yaw: 1.5106899883458738}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07999166901119936
        size_b: 0.07768642075689355
        thickness: 0.01703017885654045
        pose: {x: -0.0477681539972129, y: -0.003377210642354078, yaw: -2.7708618472418007}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04302781120877002
        size_b: 0.04451320630645979
        thickness: 0.013143662285634194
        pose: {x: -0.142721656628028, y: 0.11182232971893363, yaw: -2.424265929245236}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04262154377180121
        size_b: 0.08081601717592568
        thickness: 0.019191787630326387
        pose: {x: -0.038040353645628355, y: 0.07842461582152593, yaw: -1.2792232145706852}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05279708946766287
        size_b: 0.04880081847953375
        thickness: 0.018865957855535385
        pose: {x: -0.14958881998713722, y: -0.09074568940177302, yaw: -1.042513926319769}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06526683907323663
        size_b: 0.06922453270142466
        thickness: 0.010304128293724249
        pose: {x: 0.07880917812773666, y: -0.05600644686569248, yaw: 1.2032996504945164}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06577500317116972
        size_b: 0.061517862348901
        thickness: 0.013060884086917473
        pose: {x: 0.0295351056192035, y: -0.004215678355893537, yaw: -0.8590501402949662}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05080999582695733
        size_b: 0.07085858915807812
        thickness: 0.018861587439131227
        pose: {x: -0.05699004094131167, y: -0.036648043875307956, yaw: -0.7204125047317045}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.041064496679334664
        size_b: 0.08900859703469455
        thickness: 0.010745286946537633
        pose: {x: -0.05327213469249076, y: 0.10442268907116406, yaw: 1.8324270262093902}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046601076579193886
        size_b: 0.08077209051013232
        thickness: 0.015199042324197398
        pose: {x: -0.04123202392439468, y: -0.11520607108549143, yaw: -0.4713249928092025}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08704295076847587
        size_b: 0.04712486753336511
        thickness: 0.014983802635524238
        pose: {x: 0.03190140588204329, y: -0.08291943948155858, yaw: -1.3060078647361573}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06739796598708499
        size_b: 0.04527349426959627
        thickness: 0.01545432944471676
        pose: {x: -0.12671388138640402, y: -0.056194619134527, yaw: 3.0125164420933874}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06348863251188129
        size_b: 0.0981745975678743
        thickness: 0.014187993022985311
        pose: {x: 0.033687227164057754, y: 0.08346676529307565, yaw: -1.0497398461074963}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05080051465926312
        size_b: 0.09669305907886672
        thickness: 0.010323711447431614
        pose: {x: 0.14636295774818894, y: 0.018369603785361815, yaw: 0.02267994881794788}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05059696423340471
        size_b: 0.08869975527847225
        thickness: 0.01667843271782714
        pose: {x: 0.08914129780057692, y: 0.028684860203147533, yaw: 0.036112261035339266}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05398131314011186
        size_b: 0.06899049987337555
        thickness: 0.016995980011358144
        pose: {x: -0.005803778880944993, y: 0.0139191442931908, yaw: 2.4050420944890964}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04787278791306506
        size_b: 0.05333683121885291
        thickness: 0.019016847038771184
        pose: {x: -0.04401551465231124, y: 0.0995184103915473, yaw: -2.4675145569939563}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06661957985803171
        size_b: 0.052164361442617165
        thickness: 0.014556471428434773
        pose: {x: -0.13259912918892564, y: -0.014149324873340391, yaw: 1.8228660001302277}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04693121072691236
        size_b: 0.0887177259495661
        thickness: 0.01871870279487398
        pose: {x: -0.1445912448124353, y: 0.09016822847709949, yaw: -2.720584604576171}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05063591160034508
        size_b: 0.07203614285674866
        thickness: 0.017485267071522995
        pose: {x: -0.02463326582144787, y: -0.10213216138237316, yaw: 1.4281840072839858}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08414154937513497
        size_b: 0.09093070097154789
        thickness: 0.01486475254071609
        pose: {x: 0.12245519570238952, y: 0.05155432217705447, yaw: -0.9858528497319559}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07651924207943463
        size_b: 0.0717358490244683
        thickness: 0.015945881626071082
        pose: {x: 0.09751352197389132, y: -0.08738556130981504, yaw: 3.0642459499027126}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09464952455907465
        size_b: 0.06524653633690408
        thickness: 0.01693350842101951
        pose: {x: 0.05825680769938818, y: 0.03200955893346874, yaw: 2.3943719836616477}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052991273609914485
        size_b: 0.053278510893776956
        thickness: 0.017474462794372446
        pose: {x: 0.08883441464138134, y: 0.10043981509465208, yaw: -1.0572090454682437}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05710276274348033
        size_b: 0.07095412079470258
        thickness: 0.011090926545300576
        pose: {x: -0.03491423192417409, y: -0.022400117679394663, yaw: -0.9190492658152962}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0726299352955019
        size_b: 0.05186864958214897
        thickness: 0.019997153045044035
        pose: {x: -0.13015924820701613, y: 0.09161286398177734, yaw: 0.029838050185644782}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04050030307421245
        size_b: 0.08165181791612866
        thickness: 0.011221651221474163
        pose: {x: 0.05096905451784095, y: 0.06385141481612583, yaw: -0.8088081813409325}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06356277042703508
        size_b: 0.08164771507305586
        thickness: 0.014034226238497222
        pose: {x: -0.062365104314682396, y: 0.018707062503557526, yaw: 2.1005677432124754}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042761745706627365
        size_b: 0.07688486063766961
        thickness: 0.015945545000735417
        pose: {x: 0.10420411192973786, y: 0.04706133123204595, yaw: -3.0060811552842504}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09539204692823344
        size_b: 0.07789798404310569
        thickness: 0.017306405017941444
        pose: {x: 0.0648471987121585, y: -0.06502519690201122, yaw: 2.667815294665247}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06358418880198614
        size_b: 0.05645281487236924
        thickness: 0.016660760243063476
        pose: {x: 0.08801622591379901, y: -0.01563016487511469, yaw: -2.6753315924079026}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06630127862527731
        size_b: 0.05829032553959168
        thickness: 0.018311404343506046
        pose: {x: -0.052849486708324483, y: 0.10385084543205672, yaw: 1.2239226170677657}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05615300323495829
        size_b: 0.0929119940083904
        thickness: 0.019885150701783885
        pose: {x: -0.06782685041344533, y: -0.09562795098517782, yaw: -0.4763912380893407}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09606546559931906
        size_b: 0.051093500476938745
        thickness: 0.011466084611146829
        pose: {x: -0.13914029768222597, y: -0.05267149821771121, yaw: 0.32912720812500984}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05969908867666342
        size_b: 0.09105645660402067
        thickness: 0.013647154757275884
        pose: {x: 0.01222526990194528, y: -0.11511775420673948, yaw: 0.02978775447880544}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05634243974349543
        size_b: 0.07350167321444023
        thickness: 0.017332825833412325
        pose: {x: 0.0019822855641236092, y: 0.013693079490080334, yaw: -1.303862428182305}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04459518765652135
        size_b: 0.05175582551540539
        thickness: 0.011522759076898835
        pose: {x: -0.15894216403069855, y: -0.002027009395616536, yaw: 2.6270169294488817}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04058741249745302
        size_b: 0.041114129656872174
        thickness: 0.01308171976636402
        pose: {x: -0.11016522956219169, y: 0.05061727524518886, yaw: 0.30894998012834973}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09552356468950847
        size_b: 0.04265496363311694
        thickness: 0.010572304916526231
        pose: {x: -0.06990943752593952, y: 0.08765439268936948, yaw: -0.9106751759785658}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05097297159034608
        size_b: 0.0643113054904103
        thickness: 0.019476490297304208
        pose: {x: 0.14112238172636069, y: -0.060686505704118626, yaw: -0.49098426471816703}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.043532227020401396
        size_b: 0.062325408592956474
        thickness: 0.014490567748730497
        pose: {x: -0.0893260238457227, y: 0.008966468325628973, yaw: 1.3066715579115273}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0813696927835835
        size_b: 0.07778092283244106
        thickness: 0.017181765005762566
        pose: {x: 0.1329798951362561, y: 0.051813142220530406, yaw: 2.6158740560953246}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09329554071816193
        size_b: 0.09202339373721449
        thickness: 0.019177391144510905
        pose: {x: -0.06579263043787248, y: -0.07375539588769484, yaw: -1.4169285905363456}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07253096270465187
        size_b: 0.05559828334767133
        thickness: 0.012978231533615145
        pose: {x: 0.1320400116796346, y: -0.07129493534095005, yaw: 1.9807237116885377}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08831490647580302
        size_b: 0.07175653177475731
        thickness: 0.01672807673746509
        pose: {x: -0.00207273328690577, y: -0.039888666407703416, yaw: -0.12696332981352976}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.051934814845807226
        size_b: 0.06330985491176785
        thickness: 0.019104757588409557
        pose: {x: 0.1203224603075381, y: 0.0026027169637664604, yaw: -0.5146454967169443}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09142105186603611
        size_b: 0.04992448255803622
        thickness: 0.012429681350559213
        pose: {x: -0.044530298407625735, y: 0.08360091186645566, yaw: -1.9852598486027164}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.057479664664549714
        size_b: 0.0975070234863402
        thickness: 0.018998192723717104
        pose: {x: -0.13498566957762262, y: 0.009059055428132567, yaw: 2.07393688227908}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04303793490316936
        size_b: 0.06602517610183417
        thickness: 0.01806057134297672
        pose: {x: 0.08010449360131264, y: 0.05736888175300095, yaw: -1.280333256470247}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09153348629187266
        size_b: 0.04572152037308907
        thickness: 0.012053988212131179
        pose: {x: 0.005409071643975333, y: 0.03991287278640196, yaw: 1.236049610348486}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05657264123297814
        size_b: 0.04138990866092339
        thickness: 0.018797609359559556
        pose: {x: -0.09206147071227935, y: -0.08354356572143522, yaw: -1.7658611533329747}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.055534087041154846
        size_b: 0.05669910444173788
        thickness: 0.016198938534586836
        pose: {x: -0.14738694654515708, y: -0.052862081387586204, yaw: 1.2709661913595287}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06348092289297652
        size_b: 0.04837432248688831
        thickness: 0.010751310812799848
        pose: {x: -0.05997703355697684, y: -0.00974739533916405, yaw: -3.0761998672168054}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08313711712030933
        size_b: 0.08946731467725777
        thickness: 0.018114544446196902
        pose: {x: -0.12646744458938308, y: 0.08145190810716382, yaw: 0.10400221413289579}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04524709502347896
        size_b: 0.06576121085380729
        thickness: 0.017169283797984054
        pose: {x: 0.11158568448755027, y: -0.08423267914234835, yaw: 0.9780547419520964}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04219524003571557
        size_b: 0.06077871781040134
        thickness: 0.019056627203838966
        pose: {x: 0.033420042646766124, y: 0.004404856253155398, yaw: 1.557151222688839}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04940857923811484
        size_b: 0.05406234649356183
        thickness: 0.015859869044296246
        pose: {x: -0.04279811217654003, y: -0.09229933106451768, yaw: -1.0820519960306432}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07586495316665175
        size_b: 0.06290571948434753
        thickness: 0.015596319017589866
        pose: {x: 0.025427457394545105, y: -0.08384877208585599, yaw: 1.006677655704368}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08026845105338448
        size_b: 0.04851759363362959
        thickness: 0.015533696678357377
        pose: {x: -0.007106718876101564, y: 0.08978814146902209, yaw: 0.4541474336862259}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09293409551046805
        size_b: 0.07531293518734367
        thickness: 0.012650204455288616
        pose: {x: 0.1395204956863154, y: -0.001325182545977549, yaw: -2.93705106299664}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05179222258281164
        size_b: 0.05408712488630385
        thickness: 0.01918953018185164
        pose: {x: 0.0939506901813025, y: 0.08144897482142954, yaw: -1.423161320007354}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.070747858098234
        size_b: 0.06283994929586151
        thickness: 0.011576773307309664
        pose: {x: -0.022523460073978235, y: 0.0852598108559679, yaw: 2.6196919469264746}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.049050693380066346
        size_b: 0.07645713031495896
        thickness: 0.012467024514940991
        pose: {x: 0.09090042792126388, y: -0.11339411225094664, yaw: 0.7379901069590642}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0722638276905149
        size_b: 0.09041969653912499
        thickness: 0.012318900268627215
        pose: {x: 0.03014908426238702, y: -0.01841537002610008, yaw: -1.3690686518133688}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.055859198425907475
        size_b: 0.0756704791714872
        thickness: 0.015935184005725155
        pose: {x: 0.12142525828046888, y: 0.02792653471508813, yaw: -0.8024158896845215}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07927087371063206
        size_b: 0.08940121792085293
        thickness: 0.010590520691395685
        pose: {x: 0.15339145746727137, y: -0.07013760973742085, yaw: 1.6456408496911772}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07516487144191561
        size_b: 0.07772260281580098
        thickness: 0.017088412630520165
        pose: {x: -0.1249635241067765, y: 0.09238219266559922, yaw: -2.1828210453086077}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05543940126423083
        size_b: 0.07782435410644399
        thickness: 0.019175731165336517
        pose: {x: -0.07383499090326774, y: 0.04086672852704912, yaw: -1.9496484849255642}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09076859348043803
        size_b: 0.06862792680815666
        thickness: 0.01851527856323006
        pose: {x: -0.11201708203180227, y: -0.08923166845727404, yaw: -0.6649790784646941}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05279868345042203
        size_b: 0.04679048790527909
        thickness: 0.014486605944707815
        pose: {x: 0.04384145467347664, y: 0.09080274163312307, yaw: -1.9715572861844306}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05770743142208595
        size_b: 0.05040535226370345
        thickness: 0.014414253934824837
        pose: {x: -0.1408172057244591, y: 0.08295245178138405, yaw: 1.726864067584719}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06021929494922745
        size_b: 0.06510080311781859
        thickness: 0.01116101472610484
        pose: {x: 0.1536924697679776, y: 0.029707114157729392, yaw: 1.6930685401734706}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09492575373882484
        size_b: 0.044473432652745164
        thickness: 0.015841423114073164
        pose: {x: -0.09829936710900182, y: -0.05450318842603502, yaw: -0.2088790389422197}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04670050219584803
        size_b: 0.07594159441191703
        thickness: 0.019615413770782693
        pose: {x: -0.09100079908855561, y: 0.060126140745214024, yaw: 2.3937673746729633}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06104500169271522
        size_b: 0.07353666643102677
        thickness: 0.01780941402557812
        pose: {x: 0.05891385432026716, y: 0.024070738453144613, yaw: 0.13067673428620408}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.042644458015106565
        size_b: 0.09288040699267326
        thickness: 0.011368545595713571
        pose: {x: -0.020924501346604174, y: 0.02287253819763646, yaw: 1.2185219242786127}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.050132565720815495
        size_b: 0.04172075206093442
        thickness: 0.01626050279965016
        pose: {x: 0.02218583006650035, y: -0.09016326964014448, yaw: 2.809661460586609}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07571138333150557
        size_b: 0.04157198339128488
        thickness: 0.017173527570312444
        pose: {x: 0.11876278730478587, y: -0.09015285283150479, yaw: 0.6600934519356354}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09297211466470466
        size_b: 0.05345188075619046
        thickness: 0.015845954470119362
        pose: {x: 0.02346753790962877, y: 0.11836152308348452, yaw: 0.5156482730731731}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05644461554518739
        size_b: 0.04221653385243704
        thickness: 0.016926555065526344
        pose: {x: 0.0612144530262784, y: -0.07558621801230314, yaw: -0.23271230362348794}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0469756793132825
        size_b: 0.05538564233552809
        thickness: 0.013418961160334596
        pose: {x: -0.09365270695513007, y: -0.08045153399103255, yaw: 0.3521044987042705}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08121323508128012
        size_b: 0.06181934277836181
        thickness: 0.011986399240951143
        pose: {x: -0.051154731586466246, y: -0.017616847986726164, yaw: 0.29487514367391343}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0458572084533041
        size_b: 0.07632644278152617
        thickness: 0.010994331721280538
        pose: {x: 0.11161424704794212, y: 0.01995704615676816, yaw: -1.172531570523024}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08788189603591322
        size_b: 0.07944521624032941
        thickness: 0.010509231447456125
        pose: {x: -0.011786322641431007, y: 0.06852465625604351, yaw: 2.4942401808659262}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.056658633691957914
        size_b: 0.051345721085749335
        thickness: 0.01515660904456204
        pose: {x: 0.1434307675048638, y: -0.034781471139020914, yaw: 3.0169753865645363}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04010516476023145
        size_b: 0.07309318719502403
        thickness: 0.013968740790288963
        pose: {x: 0.10367854414111224, y: 0.0733288652467598, yaw: -2.676109675166317}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05203866872112583
        size_b: 0.0771906526935791
        thickness: 0.017509004247584843
        pose: {x: -0.12128707313501311, y: 0.05185709912907177, yaw: 2.0299156830147336}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04059955995303854
        size_b: 0.05382601818362703
        thickness: 0.013096639078778278
        pose: {x: 0.015400685177791529, y: -0.05040184510089914, yaw: -1.6655328728159933}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04835726471582717
        size_b: 0.06928195520605734
        thickness: 0.01949460477407654
        pose: {x: 0.10089161490543894, y: -0.09783942707669563, yaw: -1.476925161974075}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05638158776006121
        size_b: 0.09639153251956209
        thickness: 0.014064095698060278
        pose: {x: -0.043193222073727, y: 0.03268016607229188, yaw: -1.636832336574183}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09677053552148275
        size_b: 0.05233766894776535
        thickness: 0.01896129480350438
        pose: {x: 0.1125118687709353, y: 0.09172117815127676, yaw: -0.7176126408935026}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08652053394920439
        size_b: 0.04239326500319013
        thickness: 0.01581174098844419
        pose: {x: -0.13881849737009544, y: -0.07464389021361649, yaw: 1.8553744087952726}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06006273443879146
        size_b: 0.04799832066388081
        thickness: 0.01715282689093764
        pose: {x: 0.06173095133038606, y: 0.022346480917948885, yaw: -1.2190722119401107}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04718762945248076
        size_b: 0.056623070335835045
        thickness: 0.01896162103415254
        pose: {x: -0.09576625799014042, y: -0.006631778207719818, yaw: 2.5092677348565076}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.045411237747204215
        size_b: 0.09875390080089153
        thickness: 0.018938304024404558
        pose: {x: 0.016281129560814595, y: -0.04329123402496432, yaw: -1.4278029522046933}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0467736576921108
        size_b: 0.09990205877482175
        thickness: 0.018223803544464328
        pose: {x: -0.014426583335700821, y: 0.09569246988555577, yaw: 0.32351255550189517}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0865620242185989
        size_b: 0.05057942141328412
        thickness: 0.01721200713397541
        pose: {x: -0.12980308295088272, y: 0.06879163729134916, yaw: 1.1620717190591794}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09099129245701328
        size_b: 0.06313250414132526
        thickness: 0.016261397094666827
        pose: {x: -0.12540742538490685, y: 0.05687048995342173, yaw: 0.3019216564848457}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07116051978178312
        size_b: 0.046644952448676245
        thickness: 0.010062431591273437
        pose: {x: 0.1103125009566476, y: -0.09889281861652069, yaw: -0.5346537442338946}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07602782108118006
        size_b: 0.04078457283137399
        thickness: 0.017776393146963127
        pose: {x: 0.03541872071458152, y: -0.02454962087286977, yaw: -1.1767618825645716}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06139379678097298
        size_b: 0.057369916457691496
        thickness: 0.011447631798587777
        pose: {x: -0.007308918026259298, y: 0.09606113601452096, yaw: 2.2676917646979255}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04802753820766256
        size_b: 0.07633943383268352
        thickness: 0.014235346118694215
        pose: {x: 0.10633939034677373, y: -0.04025947928011246, yaw: -0.7315892058022153}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.062153369958613355
        size_b: 0.07488213695183307
        thickness: 0.01790247811701482
        pose: {x: 0.14344128021796557, y: 0.0037853530122431978, yaw: 2.645346439589928}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08338947228742774
        size_b: 0.09452873359203667
        thickness: 0.019833109396533263
        pose: {x: 0.0819117347712621, y: 0.0530384848177628, yaw: 1.8863179982470095}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09959726766840984
        size_b: 0.07877763191445743
        thickness: 0.010041557307682759
        pose: {x: -0.09903203671436157, y: -0.055181180906495514, yaw: 0.7689451051670328}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08525992799420859
        size_b: 0.04331736398789814
        thickness: 0.012719111681260378
        pose: {x: -0.025672331146535027, y: -0.07381162443725842, yaw: 1.6564566235034404}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06106500069777311
        size_b: 0.05510267359008104
        thickness: 0.011695132643719366
        pose: {x: 0.12770079595876485, y: -0.09210847502076477, yaw: -0.7220275674000542}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08157135464899251
        size_b: 0.09263076672635263
        thickness: 0.01137926311255911
        pose: {x: -0.0016383838592727573, y: 0.053223251934102905, yaw: -1.9988240505998143}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07511799025998867
        size_b: 0.08073406399538087
        thickness: 0.011379358295212675
        pose: {x: -0.12444749175796026, y: 0.08822687344042804, yaw: -1.9027443386683747}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0414934190866423
        size_b: 0.059607363713555364
        thickness: 0.01619343023051813
        pose: {x: 0.1311496881387588, y: 0.07502569630709072, yaw: 3.104631080441785}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.056490853069485675
        size_b: 0.057000590947147364
        thickness: 0.017691625518065107
        pose: {x: 0.09292806368039039, y: 0.015059358676703993, yaw: -2.1394536217619677}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08077875554583386
        size_b: 0.06633973634755032
        thickness: 0.01040406625533467
        pose: {x: 0.006403105068818665, y: -0.06680561078837353, yaw: 1.7234006902130776}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06026494321847316
        size_b: 0.04751441857018166
        thickness: 0.010608016213533219
        pose: {x: -0.08432575544081874, y: -0.069449002069939, yaw: -2.757932850153744}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07293530065539597
        size_b: 0.043622200070322734
        thickness: 0.016977912784492295
        pose: {x: -0.132185079746553, y: -0.01693661516448279, yaw: 1.267888676506895}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04703368474881148
        size_b: 0.08221635388950904
        thickness: 0.019664952058989976
        pose: {x: -0.04979355191932644, y: -0.018659806395068104, yaw: 0.675703847401941}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06679917222165424
        size_b: 0.06463153110048227
        thickness: 0.01661237270158318
        pose: {x: 0.13183489762680953, y: 0.081467122201729, yaw: -2.2856131202763637}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.050749537915104476
        size_b: 0.06074495638106976
        thickness: 0.012492988659042529
        pose: {x: 0.015438763778523518, y: -0.10013283683669472, yaw: 1.4627257595391487}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09697866934221328
        size_b: 0.08627660339212301
        thickness: 0.012469284493019518
        pose: {x: 0.07267084979031666, y: 0.02023465833330171, yaw: -1.2706518526606803}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05501604422324533
        size_b: 0.0675473493963993
        thickness: 0.013145125545919921
        pose: {x: -0.06705261887559069, y: -0.07679109591622404, yaw: 2.3066707696517277}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06557659402676687
        size_b: 0.0772865123342825
        thickness: 0.01010249989904966
        pose: {x: -0.021546011195779008, y: 0.033189755510707686, yaw: 0.2801472773656921}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.052704875584387204
        size_b: 0.07334215736639084
        thickness: 0.018332505146916478
        pose: {x: 0.12078752997201972, y: -0.036029418657939766, yaw: 2.0028893693314798}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07860796068994325
        size_b: 0.07841509845852027
        thickness: 0.01742506516815781
        pose: {x: -0.13561325634250193, y: 0.06491030031374401, yaw: 0.07104563506753347}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.048863257859547815
        size_b: 0.07692156634665127
        thickness: 0.015775940703525212
        pose: {x: -0.08746997501665951, y: 0.09518855660848058, yaw: -2.826485496874926}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0926699261417052
        size_b: 0.0405480519799858
        thickness: 0.01552615676525367
        pose: {x: -0.13405903507333938, y: -0.07153285323845512, yaw: 2.20116049026983}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04278959437013467
        size_b: 0.06424820402950998
        thickness: 0.011244072227116552
        pose: {x: -0.07294914546380389, y: -0.0946176337737029, yaw: -2.3932717326265247}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09026959520856415
        size_b: 0.04489318855959351
        thickness: 0.01632035166885167
        pose: {x: -0.10445479000837257, y: 0.01917642593528071, yaw: -0.5257093448873325}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07275737010253447
        size_b: 0.07515857555731353
        thickness: 0.014256018025247038
        pose: {x: 0.1268352992247266, y: 0.01526029142357771, yaw: -2.358323257334976}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.050490172823145496
        size_b: 0.04413336980405222
        thickness: 0.011987123691759449
        pose: {x: -0.034826283841878664, y: 0.09940540901068681, yaw: 0.9608415538595887}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08014207850653021
        size_b: 0.06595269438547494
        thickness: 0.018793197374959218
        pose: {x: 0.019820380453448055, y: -0.052434780853616414, yaw: 1.1167491197198478}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0608785675863947
        size_b: 0.05885960638584818
        thickness: 0.011483235575635931
        pose: {x: -0.14429955122447524, y: -0.10318737728940541, yaw: -1.2820725456490656}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07375626247409589
        size_b: 0.05531398725264074
        thickness: 0.01917601536470344
        pose: {x: 0.1341474294879648, y: -0.06745579614851827, yaw: 1.5696840733602144}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04989247540257721
        size_b: 0.07665377682923505
        thickness: 0.01619572397537557
        pose: {x: -0.09767012280402788, y: 0.11644777238790416, yaw: -2.9268751267635036}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09207523037509582
        size_b: 0.09717460608178684
        thickness: 0.010047482404998195
        pose: {x: 0.041052023735009435, y: 0.07672657273486264, yaw: -1.7510183791203926}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09037883027152624
        size_b: 0.06300056627623782
        thickness: 0.015931080257511374
        pose: {x: -0.1142168791547672, y: 0.0006213864769130384, yaw: 1.5963271941623205}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07695367663646398
        size_b: 0.09509322899864683
        thickness: 0.010634180411311778
        pose: {x: 0.03202991616046866, y: 0.026994763780542275, yaw: -1.3273292333279954}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.041124809782250915
        size_b: 0.050649772835501906
        thickness: 0.013842012138590713
        pose: {x: 0.06625291910625233, y: -0.09215483623506757, yaw: 1.5158108066345948}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.047176847696829005
        size_b: 0.05525968451008174
        thickness: 0.015961362759528416
        pose: {x: -0.07411633934496979, y: 0.12326994634721844, yaw: 1.132634425381525}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053557731067487006
        size_b: 0.0870222437234748
        thickness: 0.010207529654027553
        pose: {x: 0.02822219053205896, y: 0.10638098428992301, yaw: -1.5522885858033235}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06644845098495229
        size_b: 0.056153658190286754
        thickness: 0.015665892658121527
        pose: {x: -0.13000846027134033, y: 0.09384789855710746, yaw: -1.3888106638999684}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05635991406875135
        size_b: 0.06840488923968244
        thickness: 0.011198162830819317
        pose: {x: 0.09009776137415706, y: -0.005784125959456238, yaw: 1.1109996210805368}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06176549224731506
        size_b: 0.05713779179022202
        thickness: 0.01901924352952177
        pose: {x: -0.027073253852707035, y: -0.06922933010477257, yaw: -2.5755035565322846}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.043945466178243096
        size_b: 0.07100624628504049
        thickness: 0.0198442864427825
        pose: {x: 0.13830868135213828, y: 0.08719302453441358, yaw: -2.561360991522146}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.056910749142024375
        size_b: 0.05618331741073683
        thickness: 0.011969704378895416
        pose: {x: 0.03724971161438695, y: -0.021230254367238396, yaw: 0.2793220851607936}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09584713347553811
        size_b: 0.06978974278336085
        thickness: 0.014553116160451584
        pose: {x: -0.07058783215697126, y: 0.10176702604073293, yaw: -1.9303528500754414}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04942621288803892
        size_b: 0.04616748134261005
        thickness: 0.011950660659317863
        pose: {x: 0.10423666025490327, y: -0.06932747931559201, yaw: -3.0369088624910097}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.051820492944509085
        size_b: 0.06297840390640967
        thickness: 0.014274403652446751
        pose: {x: 0.033388190137401214, y: 0.09767345504749006, yaw: 2.219693249163356}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.056748984378839115
        size_b: 0.04462991974602515
        thickness: 0.01710013647008411
        pose: {x: -0.12468905013631632, y: 0.013667436584452769, yaw: -2.449732002614389}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.046893140292293065
        size_b: 0.04893063255486729
        thickness: 0.018824088445009327
        pose: {x: 0.09178162108113233, y: 0.021635175045229632, yaw: -0.7920816864372173}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04433429695853552
        size_b: 0.04290214223633222
        thickness: 0.018770450753173892
        pose: {x: -0.030959668700189097, y: -0.006211583872227283, yaw: 2.3288603286330876}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04162302719498584
        size_b: 0.059743326891913896
        thickness: 0.010397187992366785
        pose: {x: 0.029916645299970818, y: -0.10290920018340691, yaw: 1.3381148412609685}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04854889602927377
        size_b: 0.07566184351760764
        thickness: 0.010311747992995854
        pose: {x: 0.1413706478055282, y: 0.012765428773224674, yaw: -0.34061557357602856}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04267439991077866
        size_b: 0.05678423598859403
        thickness: 0.01721911849660821
        pose: {x: 0.05620735817367126, y: -0.0897789440149287, yaw: 0.27136723271292107}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.049407153798372724
        size_b: 0.07052428266344185
        thickness: 0.01639780192492902
        pose: {x: 0.05467715925489608, y: 0.03894368420142999, yaw: -2.517145099998699}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07741194029347714
        size_b: 0.058303494491545566
        thickness: 0.010887718675739625
        pose: {x: 0.13669621486226122, y: 0.07912401399230326, yaw: 2.2349089738067587}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08467249675092389
        size_b: 0.09354088516372794
        thickness: 0.014470633277015463
        pose: {x: 0.1387006985394911, y: -0.06527233742041674, yaw: -0.8601042558982899}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07984176347472312
        size_b: 0.047650417359521115
        thickness: 0.011351913818402231
        pose: {x: -0.13440879035804276, y: 0.08037693102807789, yaw: 2.017698647978114}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.055167484162099586
        size_b: 0.05589322218109648
        thickness: 0.01820590366430859
        pose: {x: -0.14780163419774442, y: -0.017013232204901252, yaw: 2.6043280797504806}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09324618883837195
        size_b: 0.09518897441391456
        thickness: 0.015569745379701665
        pose: {x: -0.0005310707814978333, y: -0.054867741210790216, yaw: -1.1935602396029086}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.048751657484148204
        size_b: 0.09815607502060102
        thickness: 0.012267357077912003
        pose: {x: -0.05054078355088823, y: 0.03433289825291827, yaw: 0.2968098798070229}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05302771680908476
        size_b: 0.05838731934362144
        thickness: 0.01702229253072679
        pose: {x: -0.03121865610103494, y: 0.11863006006752286, yaw: -1.149716026515103}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08149995169956717
        size_b: 0.07531205756308373
        thickness: 0.010945678846518203
        pose: {x: 0.07471375034686453, y: -0.00834834581917604, yaw: 1.364403953285505}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.046321006056899025
        size_b: 0.09157083905501295
        thickness: 0.01631614909587838
        pose: {x: -0.15347376887226571, y: -0.03318227836290068, yaw: 0.12910623005776056}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052506813600750574
        size_b: 0.05789222099641017
        thickness: 0.016746562619900606
        pose: {x: 0.03231595662516312, y: -0.102659970660721, yaw: -2.8554007620037276}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.040771759628222534
        size_b: 0.07666678503935712
        thickness: 0.010598261121316767
        pose: {x: -0.12449586253042613, y: 0.030128496667691407, yaw: -0.0079362191196366}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05132585693155888
        size_b: 0.055507727544305996
        thickness: 0.014273445791988578
        pose: {x: 0.13391087478470096, y: -0.008625768307348763, yaw: -0.17184098731311526}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04079395412638488
        size_b: 0.09249974698037416
        thickness: 0.011418644049037627
        pose: {x: 0.12525278020426303, y: -0.10298986556169556, yaw: -2.406900452014587}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08659862922356713
        size_b: 0.06922312992131664
        thickness: 0.01256085792625116
        pose: {x: -0.0797573969261526, y: 0.07654455697737972, yaw: 2.3879518869035357}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08740751089995832
        size_b: 0.0918017546074355
        thickness: 0.010637601704426802
        pose: {x: -0.01911353928744039, y: -0.013199021810057193, yaw: 1.608178455871304}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07171295258131466
        size_b: 0.08841168912009831
        thickness: 0.012397038759452693
        pose: {x: 0.1451786450293919, y: 0.06418853417679343, yaw: 1.8505665957906547}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04969281081830633
        size_b: 0.07715964867841943
        thickness: 0.01218387871171699
        pose: {x: -0.08706732414266924, y: -0.0208958950953243, yaw: -0.09694727741125764}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.056994717140701576
        size_b: 0.07873595542885203
        thickness: 0.019093128379746735
        pose: {x: 0.13901340168579787, y: -0.08053152047584645, yaw: -1.5525121654903202}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06232441962452145
        size_b: 0.05895604820219126
        thickness: 0.01632351027514502
        pose: {x: 0.05136113469491893, y: 0.03925879974094815, yaw: -2.0519315903804207}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06114755567492257
        size_b: 0.08970199137245304
        thickness: 0.010237031763450734
        pose: {x: -0.13022804208136793, y: 0.0952498150771891, yaw: -1.4853978521088504}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0597641745780324
        size_b: 0.051009069293743936
        thickness: 0.017947580428678323
        pose: {x: -0.006030959841706651, y: -0.08126486925383114, yaw: 2.9954343196177913}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08390911435984594
        size_b: 0.06373329678797321
        thickness: 0.012816230628478285
        pose: {x: -0.038294299591924874, y: 0.06441418165086996, yaw: 1.9848137827484766}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08063780454786232
        size_b: 0.053922601120571
        thickness: 0.0144307777214129
        pose: {x: 0.006948771760656169, y: -0.01997516674736423, yaw: 0.08455881560720879}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04390940053829591
        size_b: 0.05147105721510502
        thickness: 0.012618889039152975
        pose: {x: 0.13237835470378898, y: 0.07700978691426519, yaw: 2.2445569953574322}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04621732658436473
        size_b: 0.07773438692058032
        thickness: 0.011911225721574228
        pose: {x: -0.0694353666497899, y: -0.08859394905505266, yaw: -2.093435431222147}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06029957853194928
        size_b: 0.05205122520897399
        thickness: 0.014745089452867396
        pose: {x: 0.09334328003746353, y: 0.009506082637925406, yaw: -2.652945175172272}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.050580376894074346
        size_b: 0.052027296185182544
        thickness: 0.01593182279174612
        pose: {x: -0.11395258393053018, y: -0.03482504402197653, yaw: 2.962392481546127}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08748083120441144
        size_b: 0.07834981207683585
        thickness: 0.01836148220681845
        pose: {x: -0.10541879926644956, y: 0.072911507644599, yaw: -2.2358958067904124}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06082684768856489
        size_b: 0.043514884059682644
        thickness: 0.01250958263740267
        pose: {x: 0.030150189667934868, y: 0.0734106319165018, yaw: 0.011485200948434304}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07538725228068037
        size_b: 0.06420115524439668
        thickness: 0.014795081792064305
        pose: {x: 0.13418693274489238, y: -0.07734088167030116, yaw: 2.7398411041155297}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04805306138209632
        size_b: 0.09499326125812604
        thickness: 0.01265500861202785
        pose: {x: 0.11539066380718652, y: 0.07723641749332924, yaw: 3.020205811272141}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05849547950281066
        size_b: 0.08941366662458705
        thickness: 0.011423842943141992
        pose: {x: -0.052069460737785594, y: -0.10649175215072737, yaw: 1.5416542671124285}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0640282734102034
        size_b: 0.0943581922043912
        thickness: 0.015324686388324935
        pose: {x: 0.03428173089030209, y: -0.10583088205475821, yaw: -0.6594694885648602}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05709305134552009
        size_b: 0.0544622632643926
        thickness: 0.012027296227278852
        pose: {x: -0.14558925462868705, y: -0.07911934546399965, yaw: -0.6421422847481506}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05425119693099324
        size_b: 0.043414819144240835
        thickness: 0.017760501322211415
        pose: {x: -0.04523908546170008, y: 0.11316533152077785, yaw: -1.2484984480909145}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04011474059021881
        size_b: 0.04342484464024408
        thickness: 0.012534006379669494
        pose: {x: 0.13045521081451997, y: 0.0727356972932405, yaw: -2.5201040092952067}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.051263216043376504
        size_b: 0.04898096694928046
        thickness: 0.01686854014563793
        pose: {x: 0.0725699502937606, y: 0.11584281260877011, yaw: 1.087267051075183}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05538659698574103
        size_b: 0.04137169724040047
        thickness: 0.01421562792854698
        pose: {x: 0.10200166373754879, y: 0.029295240310779624, yaw: -1.7076004900824033}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07997776302147583
        size_b: 0.07459784683341368
        thickness: 0.010225839670571625
        pose: {x: 0.09821722057757312, y: -0.07352719582395824, yaw: -2.6576946062398275}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04610756129814095
        size_b: 0.07419956805079722
        thickness: 0.019169165133113994
        pose: {x: -0.09807001266301724, y: -0.0735028362624523, yaw: 0.5373745097215421}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.056214085137841194
        size_b: 0.06662074034722033
        thickness: 0.013427573174168548
        pose: {x: -0.0391076080084046, y: -0.008455337192151302, yaw: 1.93650716166169}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0833307155936083
        size_b: 0.074758125604252
        thickness: 0.01446460990510802
        pose: {x: 0.011464935915032448, y: 0.0423671286025675, yaw: -0.3308163690840593}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06529911570205976
        size_b: 0.07859440242528623
        thickness: 0.018124169796182338
        pose: {x: 0.029976643779114714, y: -0.03896652436505499, yaw: 2.435366812464048}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09436730826605547
        size_b: 0.05357193624233946
        thickness: 0.014001702642190942
        pose: {x: -0.07912112562611644, y: -0.04321915459501789, yaw: 1.2943129293763214}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05337319919786462
        size_b: 0.0638081388528203
        thickness: 0.015092207218270294
        pose: {x: 0.13499631238266882, y: 0.008598775961755817, yaw: 2.502646102327189}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04492048334779588
        size_b: 0.08923367394278309
        thickness: 0.014916855768567373
        pose: {x: 0.08185051672792384, y: -0.013040244378174526, yaw: 3.0280496054650525}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06663230937782212
        size_b: 0.041766697966903805
        thickness: 0.011100704573679196
        pose: {x: -0.003046010864070303, y: 0.07457283946615084, yaw: -2.182243730181802}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0929241652856588
        size_b: 0.09267642470687755
        thickness: 0.014156516377118723
        pose: {x: 0.06970463665727403, y: 0.08459376911272234, yaw: 0.5454074027477889}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05060007352968407
        size_b: 0.06011827341554894
        thickness: 0.01578977076978243
        pose: {x: -0.11096422663708316, y: 0.027886158887079016, yaw: -2.3802875783011856}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07286828826941172
        size_b: 0.0759412791042352
        thickness: 0.014835601068720304
        pose: {x: 0.009247759922083126, y: 0.01171131802622763, yaw: -0.5735517287511258}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07953405313207172
        size_b: 0.08951451507010316
        thickness: 0.014897746923795065
        pose: {x: -0.13556393952082232, y: 0.10534216397936075, yaw: -1.162472633942}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0740196266321397
        size_b: 0.06699167561637827
        thickness: 0.0173148690844782
        pose: {x: -0.014627718315062543, y: -0.08580699517783685, yaw: -2.366644798607997}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05040462647001155
        size_b: 0.04232484175465355
        thickness: 0.010526962745043472
        pose: {x: 0.053247049165621896, y: 0.08452250410436532, yaw: -1.6135713798762061}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04746823756752146
        size_b: 0.06808401798882222
        thickness: 0.01809666266751523
        pose: {x: -0.06347849603005787, y: -0.08097741931399731, yaw: -1.357887628902127}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07833883435585542
        size_b: 0.07304446666415348
        thickness: 0.014185681962273104
        pose: {x: -0.13359560332864967, y: -0.019899974825484, yaw: -0.12587528164009587}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06755067267285898
        size_b: 0.06151332819721081
        thickness: 0.014725193679409294
        pose: {x: 0.021635331067691388, y: -0.005914334206183869, yaw: 2.972947937131954}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0854673229068568
        size_b: 0.08906788481818703
        thickness: 0.011553325691489397
        pose: {x: -0.03219372449786459, y: 0.10928507934020662, yaw: -0.9583595042626709}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09216689836953426
        size_b: 0.043464004805698675
        thickness: 0.016811830251536444
        pose: {x: 0.0826964559622109, y: -0.04941555123160761, yaw: -2.2745235456587607}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08661576144385782
        size_b: 0.08729422886411746
        thickness: 0.011664092998052177
        pose: {x: -0.07876110393409545, y: 0.03786634910406292, yaw: 0.7094231353025213}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08094796799811635
        size_b: 0.05483476564759696
        thickness: 0.011113850206121555
        pose: {x: 0.13212810235588038, y: 0.03677592655160877, yaw: 1.0431428447840165}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04227850706065441
        size_b: 0.0653167190970425
        thickness: 0.01257207834072291
        pose: {x: -0.14157532304715267, y: -0.09574439026493686, yaw: 2.1578561484516543}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06517776652957046
        size_b: 0.07709408193781538
        thickness: 0.01728316621789941
        pose: {x: -0.13720909162019476, y: 0.06679891779236047, yaw: 1.6033875157081194}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.050843150981598945
        size_b: 0.048583638599646005
        thickness: 0.018838221523566644
        pose: {x: 0.10168733145433531, y: -0.03789549949710412, yaw: 2.442100397282564}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08480457042237786
        size_b: 0.09812479785768263
        thickness: 0.011906998655015879
        pose: {x: 0.0442377231289198, y: 0.009192537267040196, yaw: 1.7140100787197419}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07648254925036604
        size_b: 0.0745515998143147
        thickness: 0.019148734626304113
        pose: {x: 0.03490377507433215, y: -0.07702774271944367, yaw: 0.2541040986876504}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041170016593771855
        size_b: 0.06135709504363562
        thickness: 0.01638634874384997
        pose: {x: 0.10348499166627154, y: 0.04683824402640055, yaw: 3.0324040901037526}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0711147600126792
        size_b: 0.08601651753731403
        thickness: 0.010501009450884955
        pose: {x: -0.005025161256204225, y: 0.04635670931717381, yaw: 2.047926390631962}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09267087707052726
        size_b: 0.05543387862350947
        thickness: 0.018258764875824063
        pose: {x: 0.13684238782629063, y: 0.016652837241588447, yaw: -2.528110172324129}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04080513208207325
        size_b: 0.09364675161222306
        thickness: 0.011884576344019992
        pose: {x: 0.06329955389290093, y: 0.09180209446764259, yaw: -1.3510929154889115}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09881923497647419
        size_b: 0.09630260630137535
        thickness: 0.018771820012484283
        pose: {x: -0.09423864683970935, y: -0.04749040616250749, yaw: 2.893062715314155}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.074480047333207
        size_b: 0.09690918567620836
        thickness: 0.013209532888378542
        pose: {x: 0.12825822827280756, y: 0.08996194305943297, yaw: 2.001719871997028}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05738823970656974
        size_b: 0.04567256288408658
        thickness: 0.015475929891068798
        pose: {x: 0.097966465576758, y: -0.09625290445723564, yaw: -2.136752347838903}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04759025133211335
        size_b: 0.04900793897072949
        thickness: 0.012277771277491682
        pose: {x: 0.10791936138120548, y: -0.002767977816025724, yaw: 2.618946199910666}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07917174169994744
        size_b: 0.05017165377539193
        thickness: 0.0183531566833229
        pose: {x: 0.011335283167327237, y: 0.01910706632411746, yaw: 0.8379363618265376}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.055136117036819025
        size_b: 0.05748797974924872
        thickness: 0.01858423236123509
        pose: {x: -0.11985701893712447, y: -9.62829910325369e-06, yaw: 0.2093784052369756}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09475666763646952
        size_b: 0.04050687412881938
        thickness: 0.01316351041632141
        pose: {x: -0.1334831928996918, y: -0.09629186698949987, yaw: -0.7532855468724118}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09999430528397335
        size_b: 0.09139577896157183
        thickness: 0.012044764282146443
        pose: {x: 0.033860558596661344, y: -0.06924275589477369, yaw: -0.6717636379090299}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08032348467653393
        size_b: 0.07133834034763643
        thickness: 0.019095957493010584
        pose: {x: -0.1025486793366192, y: 0.08223551974662865, yaw: -2.8411751557795206}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.061901299174795865
        size_b: 0.04487804698837067
        thickness: 0.017726816215282062
        pose: {x: -0.07117795518157931, y: -0.08447084593998644, yaw: -0.14786258570076116}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06297658634513623
        size_b: 0.04519458990219233
        thickness: 0.013022991889833371
        pose: {x: 0.051233764314371655, y: -0.10800040522436269, yaw: 1.8211553727424699}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06825003897516681
        size_b: 0.08040744819525714
        thickness: 0.015444036871472118
        pose: {x: -0.08185770918618032, y: -0.010464359023389769, yaw: -2.398763703106689}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.042015388265997856
        size_b: 0.0438891005664106
        thickness: 0.01261245845693105
        pose: {x: 0.12998474259736723, y: 0.08546820481646383, yaw: -1.4985363158161302}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09660452351148277
        size_b: 0.07755598103771463
        thickness: 0.014766098533532486
        pose: {x: -0.12800991582770255, y: 0.055830756796042824, yaw: -3.069249958176215}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08869340340633323
        size_b: 0.05819259772415625
        thickness: 0.015962891772949496
        pose: {x: -0.13230394564152065, y: -0.11348870363224559, yaw: 0.014313938831916673}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06428431627289562
        size_b: 0.059018019628922835
        thickness: 0.01652128690692365
        pose: {x: 0.10478297545938434, y: -0.015528768331260656, yaw: -0.8973863450763346}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.061446350301541025
        size_b: 0.04187870540544613
        thickness: 0.01350879655437005
        pose: {x: 0.01194317547358989, y: -0.06210679646199631, yaw: 0.35281193135484346}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06790951690270888
        size_b: 0.07697600145526973
        thickness: 0.015561036997952783
        pose: {x: 0.02724516714409747, y: 0.09972776702207528, yaw: 1.340421371574732}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04125803629290131
        size_b: 0.06060326316119315
        thickness: 0.017089550529828045
        pose: {x: 0.07816054277679005, y: 0.05379598038736566, yaw: -1.6371652398101375}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06033866765296897
        size_b: 0.05062214603011813
        thickness: 0.018307334385812446
        pose: {x: -0.05853226105566742, y: -0.08548497128790675, yaw: -1.8820112702096992}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06318675895197888
        size_b: 0.06278216677856743
        thickness: 0.011726014189110318
        pose: {x: -0.04559804264877412, y: 0.06964801251743286, yaw: -1.7751864064195024}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05077966207516271
        size_b: 0.04152746364374098
        thickness: 0.017419701201141842
        pose: {x: 0.0889762763987936, y: -0.019078453718705396, yaw: 2.4769470402684295}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04657902738652023
        size_b: 0.05006606385554188
        thickness: 0.011198047430426744
        pose: {x: -0.09595457104879118, y: 0.07734123228759596, yaw: 2.5123947265454074}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05567934787512614
        size_b: 0.045742027812884514
        thickness: 0.011232388096497677
        pose: {x: -0.010474542429457223, y: -0.11797342423321422, yaw: 2.183428542267034}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08342776771639468
        size_b: 0.0482529523556815
        thickness: 0.01773585783582023
        pose: {x: -0.08425328212937847, y: -0.014553213248129748, yaw: 0.5506257111338568}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.060018329001969524
        size_b: 0.0448645067603297
        thickness: 0.01770787177788866
        pose: {x: 0.11283470534965631, y: -0.10491609563632746, yaw: 0.4241909093241265}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04058820157794398
        size_b: 0.044838722008648794
        thickness: 0.015968984389798557
        pose: {x: 0.033214174421685505, y: 0.11562003203221127, yaw: 2.74589479646043}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06285619807164587
        size_b: 0.09696557499770861
        thickness: 0.015027428384705895
        pose: {x: 0.032413946118317216, y: 0.029541015770970014, yaw: 1.3782268186601305}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04022484356739718
        size_b: 0.09426348422698233
        thickness: 0.01885400065694503
        pose: {x: -0.1309993996944121, y: 0.06594435088066258, yaw: -0.49258128199446727}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04635816123980285
        size_b: 0.056420342462412856
        thickness: 0.019968821760173373
        pose: {x: 0.1446762618376405, y: -0.04417793566538043, yaw: 0.009455925171429236}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08583689564775399
        size_b: 0.04546027321004738
        thickness: 0.013862020319188064
        pose: {x: 0.010634878150262761, y: -0.06786952901533046, yaw: 0.9476382093006679}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07143872572386531
        size_b: 0.05219353263976759
        thickness: 0.010949429378668898
        pose: {x: -0.08955874795339809, y: -0.10888097856134216, yaw: -0.20250099080154138}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0479107187766689
        size_b: 0.08082830615811593
        thickness: 0.011724474956486335
        pose: {x: 0.15304251437635216, y: 0.07864463888293771, yaw: 1.736261897913412}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09132070657190153
        size_b: 0.05093716152455252
        thickness: 0.011058807998792346
        pose: {x: -0.0664488529660983, y: -0.03589156377335585, yaw: 0.6153707692383046}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06094982194244562
        size_b: 0.0841906130335853
        thickness: 0.011429438342277685
        pose: {x: -0.005433142842685618, y: 0.05478602789815998, yaw: 2.728803889637006}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06197148151870896
        size_b: 0.08261665723278283
        thickness: 0.01631415175632647
        pose: {x: 0.09580165491026568, y: 0.01927111483682653, yaw: 0.877312790678034}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053584876501318546
        size_b: 0.09981092825035563
        thickness: 0.019349512429242963
        pose: {x: -0.052281662975243254, y: -0.07943735535987459, yaw: -0.21864542158415778}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09853006114971677
        size_b: 0.0402001301138167
        thickness: 0.01321058514232138
        pose: {x: -0.04307369003322292, y: -0.0865560059748478, yaw: 0.5441744954418599}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08256365635852037
        size_b: 0.08179459463594255
        thickness: 0.016089950739906586
        pose: {x: 0.02604303502865357, y: 0.01317962040026821, yaw: 2.405927119161017}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07285606722292724
        size_b: 0.0574259676059304
        thickness: 0.010658096730262894
        pose: {x: 0.05653300638122888, y: -0.09430660626921349, yaw: -1.865377753884308}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04698648021033149
        size_b: 0.04383002260195164
        thickness: 0.019681612564026743
        pose: {x: -0.12524774307961767, y: 0.056517102963282884, yaw: 2.299046414203037}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07335831602596299
        size_b: 0.09957846106429397
        thickness: 0.012349084150609346
        pose: {x: -0.06275702758603728, y: 0.0009620353057300246, yaw: -0.004398042198976437}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05385794030610473
        size_b: 0.09824788133833594
        thickness: 0.019302507820905958
        pose: {x: -0.130761676359697, y: -0.005277490538237284, yaw: 1.1861955969643345}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05242165901008404
        size_b: 0.08875729182243325
        thickness: 0.017510663043263184
        pose: {x: -0.1273040488615786, y: -0.07924736376755825, yaw: -0.9643529523362586}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08122805443470713
        size_b: 0.05468170482673748
        thickness: 0.015430075916111749
        pose: {x: -0.03886170273870018, y: 0.08995138185438409, yaw: 0.8248503941341156}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08086924426844364
        size_b: 0.09641201553302546
        thickness: 0.015038695597031644
        pose: {x: 0.12310125708104078, y: 0.09983376353125678, yaw: -1.9495219956435699}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05622410081790113
        size_b: 0.05296102424021541
        thickness: 0.01222668407721769
        pose: {x: 0.1404832751521348, y: 0.07889973038219017, yaw: 2.2769991495879394}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04515746607463726
        size_b: 0.08830677374589344
        thickness: 0.012035300552970937
        pose: {x: 0.06629951774388981, y: -0.06743677239373906, yaw: 2.245944910450702}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0741454703719452
        size_b: 0.04972490753565319
        thickness: 0.019389445565873787
        pose: {x: 0.05698300372247375, y: 0.09531916144698582, yaw: 2.347295753889088}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08016775225814624
        size_b: 0.06037494396848473
        thickness: 0.019350188854514172
        pose: {x: -0.016721145304158747, y: -0.029934746118795152, yaw: -2.2335298614836034}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08291307380646759
        size_b: 0.04901557170356513
        thickness: 0.010756412079908944
        pose: {x: -0.13445631951344816, y: -0.06139761597363394, yaw: -2.8216147735211865}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05563180307097486
        size_b: 0.0625572131606029
        thickness: 0.018515775365809763
        pose: {x: -0.005916316168888269, y: 0.05129426570268869, yaw: -0.37515190081609706}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06064962911169795
        size_b: 0.0809110590102129
        thickness: 0.012091345918644492
        pose: {x: -0.10568759787104201, y: 0.10703052412987782, yaw: 2.4056526506062132}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08364704348165368
        size_b: 0.07924537059459183
        thickness: 0.016200803241661683
        pose: {x: 0.12555274342802067, y: -0.0010091017361871513, yaw: -1.391623652218978}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04223193665280055
        size_b: 0.08457712388096875
        thickness: 0.012215817534687338
        pose: {x: -0.09495848618100537, y: 0.01846041150486591, yaw: 1.3617731827826116}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08966590486925519
        size_b: 0.06085728273311673
        thickness: 0.01673898557147252
        pose: {x: -0.0025727748981144993, y: -0.09777578225005462, yaw: -2.353188543730669}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08105951959525168
        size_b: 0.0747689395152054
        thickness: 0.011789756176101661
        pose: {x: 0.13618580477489114, y: -0.03342098998716389, yaw: -0.6835023405609264}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0592200520422629
        size_b: 0.07074394584497051
        thickness: 0.015094502043255098
        pose: {x: -0.06471292762383599, y: -0.04783150187737621, yaw: 2.3033157818646055}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05221446318212727
        size_b: 0.04533202786825534
        thickness: 0.017741154626884626
        pose: {x: 0.13673462198540423, y: 0.07208855730195765, yaw: -0.6535573848514331}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08996544382797282
        size_b: 0.04161452501191436
        thickness: 0.012645719086476763
        pose: {x: -0.11402306118364079, y: 0.03674385308683714, yaw: 1.9332380632785844}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04238207104678302
        size_b: 0.05524217809961354
        thickness: 0.010564946595527279
        pose: {x: 0.06270224524702711, y: -0.07437571316049967, yaw: -3.05762833345195}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08309816240587775
        size_b: 0.058250144458530065
        thickness: 0.013501513629659977
        pose: {x: 0.05724060417900917, y: 0.031102650573399865, yaw: -1.1009287358965043}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05485033200514186
        size_b: 0.07320242792364007
        thickness: 0.01300026326588322
        pose: {x: -0.06814198908757417, y: 0.07617400298711641, yaw: 2.3558740625448813}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04100672323097225
        size_b: 0.04503187205918887
        thickness: 0.010498697492148178
        pose: {x: 0.14980653974941363, y: -0.11008475778961938, yaw: 1.3635872319336046}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0564459679254557
        size_b: 0.08534408983228291
        thickness: 0.014293600152054674
        pose: {x: 0.1516303420569137, y: 0.09161686127221463, yaw: -2.6230384621581213}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05747983857965648
        size_b: 0.06793805753963426
        thickness: 0.011010813438603101
        pose: {x: 0.05554488436824037, y: 0.04601276604666446, yaw: 1.6954209370512539}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04495639440855627
        size_b: 0.06396187170413199
        thickness: 0.010187677106751959
        pose: {x: -0.1150923497785662, y: -0.03376414822499742, yaw: -0.5013090425096669}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05986695616975905
        size_b: 0.05796014509258153
        thickness: 0.014713243328795252
        pose: {x: -0.14559336014284704, y: -0.0901365636998446, yaw: 2.4135914657515487}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04554103389588835
        size_b: 0.05160585502816996
        thickness: 0.019432399480543105
        pose: {x: 0.04625216454214809, y: -0.012074670228794077, yaw: 0.37663429304115725}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0987440753317777
        size_b: 0.06065524419925779
        thickness: 0.01407138958726452
        pose: {x: -0.1288781593850783, y: 0.10111320779687377, yaw: 0.940735264585328}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08001711597730456
        size_b: 0.06184878516045329
        thickness: 0.010588609590904246
        pose: {x: -0.0558201713440499, y: -0.019723808946554677, yaw: -1.5285271980149653}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.055046147720150214
        size_b: 0.057493617152287346
        thickness: 0.01168830058871872
        pose: {x: 0.02912059761551805, y: -0.10503146926296505, yaw: 0.8883402678729508}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06712436646378572
        size_b: 0.059547042919545226
        thickness: 0.012240024309550668
        pose: {x: 0.08170385726708321, y: -0.06534270279700977, yaw: 1.6116636595134466}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06828995659682441
        size_b: 0.06724649413618708
        thickness: 0.01185631855956258
        pose: {x: 0.02530421649950204, y: -0.09871130881888102, yaw: -2.6723382976846155}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08136814876644669
        size_b: 0.04848540788909099
        thickness: 0.012534989657223349
        pose: {x: -0.11497664010247155, y: 0.0961210302371027, yaw: 1.4691243647946344}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07602388615565922
        size_b: 0.07083021207779301
        thickness: 0.018177811613588942
        pose: {x: 0.11068154905861802, y: 0.0010809721321982657, yaw: -1.026730994517942}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04355135371288028
        size_b: 0.07751774674361434
        thickness: 0.017325174301067767
        pose: {x: 0.02512451122887313, y: 0.08264854230910043, yaw: 0.06903726107013197}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05021691915329987
        size_b: 0.06447344953050228
        thickness: 0.011615361823015211
        pose: {x: -0.15451185898536102, y: 0.05438168228715573, yaw: -2.725420450422113}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06538411893089159
        size_b: 0.08045717159663258
        thickness: 0.019383511560130122
        pose: {x: -0.12160927676523314, y: -0.06349873671577266, yaw: -1.3071196264032283}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08605980088883616
        size_b: 0.04991043873518023
        thickness: 0.014924808963981889
        pose: {x: -0.054385450171797606, y: -0.00820680502965812, yaw: -2.195012589877941}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05852170823639878
        size_b: 0.05783442652494861
        thickness: 0.016593546020336587
        pose: {x: -0.13813536272106627, y: 0.0005052656008753542, yaw: -2.967099629993993}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040024688919716674
        size_b: 0.06776300062158697
        thickness: 0.018493126905822093
        pose: {x: 0.12461454630025329, y: 0.07074405375517531, yaw: -2.912211883053757}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07339643745337979
        size_b: 0.054938498455185655
        thickness: 0.018028093305513564
        pose: {x: -0.09611460150533356, y: 0.04636706753216596, yaw: 0.13549881534265173}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04853251924199616
        size_b: 0.09893121438895729
        thickness: 0.014263806948239633
        pose: {x: -0.1538886194854659, y: -0.09627861841512211, yaw: -1.8233534137008391}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06267561885120548
        size_b: 0.0838631991812869
        thickness: 0.01422469607515803
        pose: {x: -0.13890433275597985, y: 0.08382442042472707, yaw: 1.0827434169413532}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05813611988605148
        size_b: 0.06212661801190075
        thickness: 0.015914949964419937
        pose: {x: 0.07010973521260186, y: -0.07787273591124247, yaw: 0.5568563717423016}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04543426079782677
        size_b: 0.07487879016206783
        thickness: 0.017601613106268687
        pose: {x: -0.12170502686923752, y: -0.050329667247672794, yaw: 0.28178114953272226}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04984678720993305
        size_b: 0.09406798597791288
        thickness: 0.011234841383479582
        pose: {x: 0.05373576791448656, y: -0.0002393866570448988, yaw: -0.5515257452702711}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0789450692053954
        size_b: 0.0762730267612664
        thickness: 0.0178686069705562
        pose: {x: 0.0649323839093715, y: 0.07345498278620802, yaw: 1.877406607768295}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06398406947025378
        size_b: 0.09231663129357458
        thickness: 0.011631820275087487
        pose: {x: -0.033937582381589226, y: -0.05923092308022089, yaw: 0.6353250906506407}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07823691915371513
        size_b: 0.062014823490711746
        thickness: 0.010977330742946087
        pose: {x: -0.005182750320728402, y: 0.11593923643469517, yaw: 0.5678683781175478}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04325768358180787
        size_b: 0.040631799895914145
        thickness: 0.019493602258889804
        pose: {x: -0.13930416574178237, y: -0.010330759658391975, yaw: -0.35111755008328593}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07924940194242566
        size_b: 0.09623181825320842
        thickness: 0.014936438196615668
        pose: {x: -0.07871044784435723, y: 0.014566392921230992, yaw: 1.0574132495287003}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051347537961488665
        size_b: 0.06693006515057037
        thickness: 0.019958799247285726
        pose: {x: 0.1471890182009352, y: -0.018718632130511156, yaw: -0.3515797729809198}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04097703140715405
        size_b: 0.05149167418321722
        thickness: 0.010266698676769275
        pose: {x: 0.06633337851824556, y: 0.09265736042814451, yaw: -1.0851999982438838}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08186988145857724
        size_b: 0.05515431979886072
        thickness: 0.016831186191452213
        pose: {x: 0.13262995673800523, y: 0.05356786993986662, yaw: 0.4240545010950494}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0865573596368947
        size_b: 0.06920505104131602
        thickness: 0.01581790842485082
        pose: {x: 0.10156645885659513, y: -0.10306587322222081, yaw: 2.2455124037039793}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07538296068504091
        size_b: 0.055416072235394555
        thickness: 0.018275684002981737
        pose: {x: -0.12698941300277422, y: 0.08721595941950394, yaw: 2.3029973521473943}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.060992523963174415
        size_b: 0.047961501410849094
        thickness: 0.014861291229595999
        pose: {x: -0.013455080137520725, y: 0.1204660329502017, yaw: 3.120333520898952}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09757802132164314
        size_b: 0.08107749367501904
        thickness: 0.015103538799718048
        pose: {x: 0.01003357197594068, y: -0.061429261381072825, yaw: 0.26413334540211064}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.054906758473392
        size_b: 0.07481038384257654
        thickness: 0.015933262821452798
        pose: {x: 0.047127499285292695, y: 0.0009376237761648254, yaw: 1.9897064127525361}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09047590246596823
        size_b: 0.040983028947657735
        thickness: 0.016250865484670664
        pose: {x: 0.07701993219969319, y: 0.08568992520048682, yaw: 2.7805813408891042}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0736612257800688
        size_b: 0.04252552537478748
        thickness: 0.0179236878396085
        pose: {x: -0.09366430697455033, y: -0.05531190654278449, yaw: -1.3167736880801417}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05459003128553076
        size_b: 0.06328800227147394
        thickness: 0.01454111102787551
        pose: {x: 0.148542381895946, y: -0.09564442872531645, yaw: 2.2713374049087047}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04069412657568215
        size_b: 0.06343155296215311
        thickness: 0.010133181916480214
        pose: {x: -0.15174311671606333, y: -0.019965567191286546, yaw: -1.046432737047359}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0806343326800966
        size_b: 0.056885081798879855
        thickness: 0.01666216127927015
        pose: {x: 0.02229164042313586, y: -0.07488345572266956, yaw: -2.197897129653319}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08416260880350157
        size_b: 0.043332241457217605
        thickness: 0.016285481973625712
        pose: {x: -0.023495521677613845, y: 0.04290570474349245, yaw: 1.3146326114383218}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07729722559486366
        size_b: 0.07801513425273665
        thickness: 0.017464989077680963
        pose: {x: -0.10133929400857472, y: 0.06919829986210407, yaw: 1.826501029547443}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08712092414617564
        size_b: 0.05192359668840754
        thickness: 0.01756386953498568
        pose: {x: 0.12486233076574035, y: -0.03655955810089877, yaw: -1.7272237269468813}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06441563043158065
        size_b: 0.06144883153310782
        thickness: 0.0175565649863077
        pose: {x: -0.09933573701409446, y: -0.006390738841319493, yaw: -0.9194629008550841}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0638322175929155
        size_b: 0.08713705869954003
        thickness: 0.01250583282278308
        pose: {x: 0.09570468040334149, y: 0.06838948267670689, yaw: 0.5728709327615227}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06936237890066904
        size_b: 0.06689410824200553
        thickness: 0.018136853493373344
        pose: {x: -0.1194254980196286, y: 0.087188830861543, yaw: -1.3626957828112964}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04415052568923052
        size_b: 0.0537968974010597
        thickness: 0.011614631849781724
        pose: {x: -0.09516830414958598, y: -0.11372993732404715, yaw: 1.2478614577879483}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04625561962653117
        size_b: 0.08969872021624808
        thickness: 0.014923529352179495
        pose: {x: 0.14182944513499826, y: -0.010964926789507501, yaw: 2.9127038458487444}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05048554494406737
        size_b: 0.04408245172991877
        thickness: 0.01700075809317824
        pose: {x: -0.04867249556093842, y: 0.07446111512021983, yaw: 3.0480509619074576}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0709108440734788
        size_b: 0.06677202215878164
        thickness: 0.015084981481290527
        pose: {x: 0.08283427184910844, y: -0.08641707027646844, yaw: -0.8177651525523153}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.09919473385490662
        size_b: 0.09274208815845364
        thickness: 0.01269300972741924
        pose: {x: 0.026664203083420213, y: 0.03461778924370898, yaw: 1.4906376257723384}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.050577126936749345
        size_b: 0.07521328359412355
        thickness: 0.012023411670020636
        pose: {x: -0.04832691176569223, y: -0.024434898115432965, yaw: 2.595665116584236}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0408861131151765
        size_b: 0.06336120103982004
        thickness: 0.01847886819859653
        pose: {x: -0.0759329908056758, y: -0.04793464155715316, yaw: 2.990584409962252}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06780291131401
        size_b: 0.07105948787526871
        thickness: 0.01979157868378598
        pose: {x: -0.08369808710599502, y: 0.027313947357640145, yaw: 1.4886762590471134}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08695200672106385
        size_b: 0.05317143830464307
        thickness: 0.01407872352745712
        pose: {x: -0.0014927978779490092, y: 0.03218954181521047, yaw: -2.637165138173671}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05569223765624224
        size_b: 0.07487372944281813
        thickness: 0.019811250120191894
        pose: {x: 0.10815698467995913, y: 0.08670988288249759, yaw: 1.2123664661332159}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044184724247492604
        size_b: 0.07173600121069487
        thickness: 0.013544086509333166
        pose: {x: -0.13609172153433108, y: -0.08110340023008164, yaw: -2.634057857917505}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04515315570624042
        size_b: 0.060632337175091006
        thickness: 0.019982610216008133
        pose: {x: 0.15613395814918998, y: 0.04473285939839661, yaw: 3.050154714413609}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060070795178002234
        size_b: 0.04709714829829896
        thickness: 0.0113474002953896
        pose: {x: 0.1081616854539286, y: -0.07211403077841556, yaw: 2.804469413478574}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04766680846069388
        size_b: 0.05071356519229038
        thickness: 0.0160243442816082
        pose: {x: 0.07888856956553666, y: 0.012579658254436521, yaw: -1.6059725113417012}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05334772192045053
        size_b: 0.04569197327107678
        thickness: 0.01925020547679012
        pose: {x: 0.039409436892049454, y: -0.053069749872609484, yaw: -1.9394803555409594}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0838250388701259
        size_b: 0.07761207782876373
        thickness: 0.018226235923297196
        pose: {x: 0.025987594711347595, y: -0.02076628088735151, yaw: -2.8163025104867945}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0564231652855149
        size_b: 0.07808531243305111
        thickness: 0.017106689329765272
        pose: {x: -0.13723354460508302, y: 0.04652223982878406, yaw: -1.405769155839436}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08113688155104312
        size_b: 0.04069004686581672
        thickness: 0.01891990162610301
        pose: {x: -0.03552662989229105, y: 0.05616778051967289, yaw: -0.34937527380399613}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052152150515913945
        size_b: 0.050524663792272724
        thickness: 0.01615000493509966
        pose: {x: 0.13420717245529515, y: 0.00792884321989451, yaw: -1.9220322846333695}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08070284937927859
        size_b: 0.052911641368311814
        thickness: 0.013223365113587075
        pose: {x: -0.0874489917786394, y: -0.08539008503355561, yaw: 1.1856741561541275}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040164029037584384
        size_b: 0.09174129841657325
        thickness: 0.013056691044133388
        pose: {x: 0.059428126817493154, y: -0.0939004994890276, yaw: -1.6727038402319425}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06590124700725057
        size_b: 0.09454370032476746
        thickness: 0.012551344547420346
        pose: {x: -0.1227569762573453, y: 0.10737854419074644, yaw: 0.7585809629193183}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04836234202409592
        size_b: 0.051751604688500624
        thickness: 0.013431306373922647
        pose: {x: 0.09223062477658908, y: 0.07805771012762602, yaw: -3.118060873905942}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040662710988843324
        size_b: 0.043001901043874635
        thickness: 0.013128702000052376
        pose: {x: -0.06647394247703872, y: -0.0032275161981144274, yaw: 0.053588771333995755}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0756908783911511
        size_b: 0.04679926435924172
        thickness: 0.015519149466102044
        pose: {x: 0.14542798166918167, y: 0.02366621454882581, yaw: -2.6919185358932585}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.049796640665638686
        size_b: 0.08662022374350234
        thickness: 0.011124686244241254
        pose: {x: -0.11261055419201381, y: -0.011907999737019836, yaw: -2.422489456287298}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06767672393443203
        size_b: 0.055035604763099495
        thickness: 0.015007918654574537
        pose: {x: -0.04572664622218309, y: 0.05546074745425289, yaw: -2.824253067341913}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08692008460265785
        size_b: 0.06322503543418487
        thickness: 0.01815794662464605
        pose: {x: -0.09645684510661019, y: -0.0629393152385833, yaw: 3.1014026658269094}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08444939563417028
        size_b: 0.06726917748886325
        thickness: 0.010701276881129674
        pose: {x: 0.05409892020276916, y: -0.0579494508928092, yaw: -1.8710193493465719}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.054995932220426806
        size_b: 0.06428105308886961
        thickness: 0.010462485654114465
        pose: {x: 0.112814703903904, y: 0.07560061250893796, yaw: 1.640140238666576}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06541962123168238
        size_b: 0.054800712049313235
        thickness: 0.011848365687251606
        pose: {x: -0.03145225598683654, y: -0.10125392047026552, yaw: -0.12631401899786887}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0490745421775972
        size_b: 0.04185244008146453
        thickness: 0.012724668486215838
        pose: {x: -0.10929000751524563, y: 0.08079218052250114, yaw: -0.6798278204499928}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05285557164697448
        size_b: 0.09086724687978612
        thickness: 0.014498003318184264
        pose: {x: 0.11919546773560383, y: -0.06468592507955452, yaw: -1.2380475946123086}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09206685356858527
        size_b: 0.04294869893266533
        thickness: 0.01871463522455815
        pose: {x: -0.03478963242137137, y: 0.025288299268534153, yaw: 0.7030211182902311}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0809249579692349
        size_b: 0.08791388646363009
        thickness: 0.013634886923680633
        pose: {x: -0.1251158377410861, y: 0.07953717109995351, yaw: -1.9549342488381298}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.043594148592908465
        size_b: 0.09224646182154908
        thickness: 0.01706923403108291
        pose: {x: -0.12011241930519564, y: -0.018262430959614342, yaw: 0.9302477390641748}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07808932915116831
        size_b: 0.044691958362433885
        thickness: 0.017506846786215245
        pose: {x: 0.11436686269687815, y: -0.00160774520497442, yaw: -2.6660164492680622}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.042132087108034115
        size_b: 0.07902076371581082
        thickness: 0.016486983152906542
        pose: {x: 0.131204665142697, y: 0.07808589418312209, yaw: 2.497441506422411}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05238701698102922
        size_b: 0.0760650497882899
        thickness: 0.01843324189288295
        pose: {x: 0.05218010226285491, y: -0.03170275946366831, yaw: 0.10253481837389344}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07449023137212765
        size_b: 0.04541493394939344
        thickness: 0.018372292343389607
        pose: {x: -0.11772801838156671, y: -0.09374788287046318, yaw: 2.19501786817541}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08650569201328742
        size_b: 0.07765361742929272
        thickness: 0.012709186422692186
        pose: {x: -0.06293489779476748, y: -0.05752409341623689, yaw: -2.7428084922844618}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06202771414194966
        size_b: 0.06931665287618918
        thickness: 0.014577982431124823
        pose: {x: 0.05986118525637188, y: -0.09104489553123851, yaw: -1.3397952632554315}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07390648755301257
        size_b: 0.08249081784252281
        thickness: 0.014870119922710472
        pose: {x: 0.11783910418840945, y: 0.05884255668625013, yaw: -0.7382471025927435}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.045943257600584764
        size_b: 0.07485860121279497
        thickness: 0.013155852934596417
        pose: {x: -0.12129243903288531, y: -0.04254305887549038, yaw: -0.9612577526426462}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.058905974167174316
        size_b: 0.04877922230393181
        thickness: 0.01658231271754832
        pose: {x: 0.13347458199303966, y: -0.08834821521598168, yaw: 0.8694375294045766}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07125061342807389
        size_b: 0.07061097884920434
        thickness: 0.010250472120593655
        pose: {x: -0.11325077917176264, y: 0.053842549668997375, yaw: 1.27105885615042}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07262350349502628
        size_b: 0.08790764177671503
        thickness: 0.017167193620221732
        pose: {x: 0.02623274168596329, y: -0.08173074579797521, yaw: 2.5236139705309384}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07529674768187312
        size_b: 0.04601405794168302
        thickness: 0.013290418433422225
        pose: {x: -0.032045400888649794, y: -0.024330359680897265, yaw: -2.486203001296179}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07279174239973893
        size_b: 0.0640985616016228
        thickness: 0.014052356598584306
        pose: {x: -0.0194833929687086, y: 0.050799742203515325, yaw: 1.5599767976062813}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07026768423127974
        size_b: 0.056165221249127095
        thickness: 0.011161995713391737
        pose: {x: 0.054604966671783634, y: 0.014735440096242697, yaw: 0.2692501064331232}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04403618617534575
        size_b: 0.06374621192663915
        thickness: 0.01137171135655934
        pose: {x: 0.05069699708020678, y: 0.07701388876517781, yaw: 2.708160978486357}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06205834901503397
        size_b: 0.06792825507702141
        thickness: 0.018976404307921163
        pose: {x: -0.018330702974713314, y: 0.06805380467569119, yaw: 1.503373592570867}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.083211160199298
        size_b: 0.0423843711101617
        thickness: 0.013534072663838236
        pose: {x: 0.0586739722320295, y: 0.030702356519616475, yaw: -3.0382589340776884}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04338022639357397
        size_b: 0.06773560423551278
        thickness: 0.018607196560615498
        pose: {x: -0.10662948516026184, y: -0.09423323274367876, yaw: -2.5291945948032053}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.047056225178090466
        size_b: 0.04829869410288383
        thickness: 0.01203453332000581
        pose: {x: 0.08988923979445204, y: -0.11652579782787437, yaw: 1.4611643061455704}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07724414282361705
        size_b: 0.0788082533570297
        thickness: 0.01313601305326407
        pose: {x: -0.031034762800449367, y: -0.050151929872898085, yaw: -0.6310793083888311}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.043374955607990824
        size_b: 0.04159704160744586
        thickness: 0.01837335541505522
        pose: {x: -0.07465271370216722, y: 0.10305990299352111, yaw: -3.0891558399982406}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.065865610211831
        size_b: 0.07464228950253851
        thickness: 0.011567169351014055
        pose: {x: -0.08906916322209067, y: 0.022608580748907064, yaw: -1.2307710949550066}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04299484464826397
        size_b: 0.04450233164637905
        thickness: 0.011900240891108214
        pose: {x: 0.04260004930784145, y: -0.022907522078881554, yaw: 1.9216329719327554}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05763488747284615
        size_b: 0.05355895759765635
        thickness: 0.011070421295959506
        pose: {x: 0.1376383079928379, y: 0.08237236731425229, yaw: -1.2431125931296982}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.065077784183167
        size_b: 0.0834026504342702
        thickness: 0.014038736270619183
        pose: {x: -0.12677030465094677, y: 0.06229428343393012, yaw: -1.5237255488683163}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06039227233684223
        size_b: 0.045247398398690734
        thickness: 0.019342796986511673
        pose: {x: 0.014685234373894657, y: 0.07280518873488298, yaw: -2.805876840492279}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07556821863882798
        size_b: 0.07594792290334364
        thickness: 0.014551679475458469
        pose: {x: -0.055215211217098034, y: 0.021758628860710977, yaw: 0.06176771071215725}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07594519473500311
        size_b: 0.06637556196406959
        thickness: 0.01561150119354038
        pose: {x: 0.13701344978363225, y: 0.039015321054401475, yaw: 2.129145102835504}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08710423770815125
        size_b: 0.059296813216418096
        thickness: 0.011470355943769432
        pose: {x: 0.08238482996634663, y: -0.08933935051604514, yaw: -0.4685365358653315}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09258183705882315
        size_b: 0.08854374942136183
        thickness: 0.010431852299104134
        pose: {x: -0.014386022587210029, y: -0.04285650622688714, yaw: -1.758201710136113}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04447417616575382
        size_b: 0.05808806255229988
        thickness: 0.011722447611192777
        pose: {x: 0.11885256345723719, y: 0.10876169959744245, yaw: -1.3374442996024019}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04174990485328683
        size_b: 0.06747222847287566
        thickness: 0.010068354181639053
        pose: {x: 0.15607370384936423, y: -0.05332454599613763, yaw: -1.8646701225798417}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09231218238128186
        size_b: 0.09884093489518121
        thickness: 0.017736507683957195
        pose: {x: -0.12205607078180557, y: -0.05159306165998842, yaw: -1.4696253597676545}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07881597421913766
        size_b: 0.0410489242813927
        thickness: 0.012301382742033505
        pose: {x: 0.019382605150530058, y: 0.040732448758177775, yaw: 2.237628423658199}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08148916688297926
        size_b: 0.05196079125224478
        thickness: 0.010236914153977953
        pose: {x: -0.10468582053999748, y: -0.04626376722936658, yaw: -1.3924853899141516}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04017273162089802
        size_b: 0.0838721096798676
        thickness: 0.01003765691595371
        pose: {x: 0.08596315662827084, y: 0.00046352567700030933, yaw: 1.5294975179661812}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08451209505224808
        size_b: 0.05843264139251937
        thickness: 0.01176447797560638
        pose: {x: 0.11645313871053528, y: 0.09662176861529317, yaw: 1.3095740225672445}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0747358357636684
        size_b: 0.06287546311354139
        thickness: 0.012371966192510383
        pose: {x: 0.0833056814517468, y: -0.08398428839148286, yaw: 1.6317989792280567}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04213017762010647
        size_b: 0.05824106131651576
        thickness: 0.018698821025971805
        pose: {x: -0.15818189437755698, y: -0.04103035503941441, yaw: 1.9816172193705786}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08388500473099153
        size_b: 0.05685882668711845
        thickness: 0.012938129097453888
        pose: {x: -0.10631890373089037, y: 0.04333230454098233, yaw: -1.4361752003559367}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044175490707279504
        size_b: 0.06742054291650659
        thickness: 0.016855468293183705
        pose: {x: 0.12945847037264704, y: 0.0142409373752376, yaw: -2.755321066743094}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07650406442496753
        size_b: 0.06057266103034925
        thickness: 0.015443223974689675
        pose: {x: 0.009359847603738147, y: -0.0611229105128229, yaw: -0.02260616356813472}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04823768199642506
        size_b: 0.06241051208505809
        thickness: 0.017586500708544957
        pose: {x: -0.00505403622843606, y: -0.09708818335425567, yaw: 0.9814467660176591}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052392909945526256
        size_b: 0.0463105163468686
        thickness: 0.018251144654760566
        pose: {x: 0.01194376831750002, y: -0.041962640464692016, yaw: 2.496533337935639}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0665721179854727
        size_b: 0.08131312581730063
        thickness: 0.0177722288920029
        pose: {x: 0.12051594267976826, y: 0.01550124797449376, yaw: -0.6425082703566862}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09513740130841489
        size_b: 0.07643455717624861
        thickness: 0.01869702188076245
        pose: {x: -0.10757582612220824, y: 0.06310103212486565, yaw: -1.5065121279021987}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.059078581725334714
        size_b: 0.05718115333849311
        thickness: 0.012828251648389855
        pose: {x: 0.08429658107610818, y: 0.09708813021375448, yaw: 1.5642621128455918}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0678422635322693
        size_b: 0.04991470539467939
        thickness: 0.014134619218251787
        pose: {x: 0.05492345222323097, y: 0.032472821505961896, yaw: -0.6415732082170376}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09153143136599387
        size_b: 0.05840589688446107
        thickness: 0.019796233902919
        pose: {x: 0.09264473157734357, y: -0.048947735541314735, yaw: 0.1972809558191737}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06512466042729288
        size_b: 0.09781386011847981
        thickness: 0.011153692727184389
        pose: {x: -0.08128874712522417, y: -0.07083320734717706, yaw: 1.6877585018227546}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04564155014564491
        size_b: 0.08925430073137179
        thickness: 0.015131481228981808
        pose: {x: -0.021182731825359596, y: 0.08852439469555312, yaw: 2.8771756876244634}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07315023710586455
        size_b: 0.07822107318628341
        thickness: 0.019271483738560278
        pose: {x: -0.034771514884002014, y: 0.10745672592112193, yaw: -2.8509434325413245}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04605074529444314
        size_b: 0.04131049949205835
        thickness: 0.014245542664522059
        pose: {x: -0.09434977657982933, y: -0.11201245644274607, yaw: 1.5956913368930339}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06263614362086081
        size_b: 0.04689403511743422
        thickness: 0.016661177048358598
        pose: {x: 0.06786537219917177, y: -0.04445212871919994, yaw: 0.8717264968341967}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06835071351884271
        size_b: 0.0719515975121616
        thickness: 0.018853780356511377
        pose: {x: -0.09545256991281742, y: 0.04957224660519091, yaw: -2.719631450440725}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0826612490261703
        size_b: 0.07628443994286142
        thickness: 0.012366107498490464
        pose: {x: 0.06388856857312847, y: 0.041253821190060935, yaw: 2.1593394561503576}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.053981008807161404
        size_b: 0.06183526092510448
        thickness: 0.016249891399139283
        pose: {x: 0.1490356606499834, y: -0.057778852870435896, yaw: -1.0226104107690515}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05999703945715414
        size_b: 0.06299653631591293
        thickness: 0.017918470665519284
        pose: {x: 0.008719553565126575, y: -0.08915606580762053, yaw: -1.1101636870555693}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0774339915022717
        size_b: 0.06111003210935334
        thickness: 0.011295516259278137
        pose: {x: 0.1378776470376444, y: 0.018464394604275958, yaw: 2.1420422387384868}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08075066587284203
        size_b: 0.09787920873072244
        thickness: 0.011632493143003391
        pose: {x: -0.0465510340696777, y: -0.036176947444189256, yaw: 1.8625744155136648}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.060444434093123486
        size_b: 0.06982721825179881
        thickness: 0.016330463083713255
        pose: {x: -0.12791235162514583, y: -0.09242852724820291, yaw: 0.8796425518560032}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.049365237492407996
        size_b: 0.05390215947691206
        thickness: 0.013460791121404574
        pose: {x: 0.07904030345850724, y: 0.0937349708262617, yaw: 0.3256708668776884}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07264496851936145
        size_b: 0.07036885917858872
        thickness: 0.015029339666293742
        pose: {x: -0.06436020634073376, y: -0.10262955941694721, yaw: 0.4915826108655028}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06460845744284928
        size_b: 0.0599250472731158
        thickness: 0.01661826313714613
        pose: {x: 0.11077305890829017, y: -0.10073253943366123, yaw: 0.679272071030212}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04915381844910112
        size_b: 0.0858070405044099
        thickness: 0.013156473650371675
        pose: {x: -0.09461755887518257, y: 0.07301105314946674, yaw: 1.1658720369156628}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08989797858449952
        size_b: 0.0497974805912798
        thickness: 0.018415931750165662
        pose: {x: 0.015863291362215814, y: 0.017480674532363516, yaw: 0.543102304996109}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048187633277874675
        size_b: 0.08902606721782044
        thickness: 0.01658236600863746
        pose: {x: -0.052769828776410566, y: 0.11460636427210308, yaw: 0.6087768927086556}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.051278664861934914
        size_b: 0.077579429995619
        thickness: 0.017778797162175976
        pose: {x: -0.10028732773715379, y: -0.0070162239593313525, yaw: 0.7836252697933368}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09780839763355362
        size_b: 0.06781023262091153
        thickness: 0.01519499474641282
        pose: {x: 0.1053538122395398, y: 0.05201773486588945, yaw: 1.3526965406718316}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04745892219533128
        size_b: 0.05306311251491795
        thickness: 0.011324335479114623
        pose: {x: -0.030593363775880733, y: 0.010036469217070132, yaw: 1.489528992170281}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.063114195820708
        size_b: 0.054187293908735876
        thickness: 0.014164680042568493
        pose: {x: 0.006782048203487795, y: -0.09546909531065595, yaw: -0.733456573329065}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04023414642838768
        size_b: 0.05190591056979371
        thickness: 0.015691747807974093
        pose: {x: 0.13720863561560034, y: -0.011891620837994249, yaw: -2.08196319018919}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04951105759449513
        size_b: 0.06328458735233777
        thickness: 0.011934295687211875
        pose: {x: 0.10595962643054443, y: 0.07345608010710039, yaw: 1.4937179229258835}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05702475238492636
        size_b: 0.06615600326258891
        thickness: 0.013967177074592836
        pose: {x: -0.14501461250867562, y: 0.05778612617166923, yaw: -2.000655620032913}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06197502444808828
        size_b: 0.04455556427948718
        thickness: 0.01616018903028825
        pose: {x: 0.011824458034607799, y: 0.05761396583110184, yaw: -0.8264797481859718}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.041031681033321755
        size_b: 0.0499840132397087
        thickness: 0.015295850892464869
        pose: {x: -0.07656740492932865, y: -0.04429487733714041, yaw: 0.6271605829934304}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0881978955706588
        size_b: 0.07057630924338566
        thickness: 0.012398395498485468
        pose: {x: -0.08781112458302053, y: 0.0877453116905737, yaw: -3.085992050997473}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08719898425898517
        size_b: 0.06821134997843634
        thickness: 0.01924404133777529
        pose: {x: 0.0719734679629179, y: -0.05148669466125308, yaw: 1.6958425040387972}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08607786393305077
        size_b: 0.06953633261736171
        thickness: 0.017679932604502527
        pose: {x: -0.11912650468347674, y: -0.08726900771959283, yaw: 0.662435392730202}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.058824131609409816
        size_b: 0.07809849770943117
        thickness: 0.018640115254126195
        pose: {x: -0.023935048154898747, y: -0.0611421333805551, yaw: -1.0421879637408802}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.047958178752906505
        size_b: 0.05265765272545517
        thickness: 0.018916822278606457
        pose: {x: 0.143539111744763, y: -0.023951606329877168, yaw: 0.5299513504544708}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04279705950781718
        size_b: 0.0991020898262089
        thickness: 0.01437316924523913
        pose: {x: -0.0651627864722295, y: 0.1174245182218564, yaw: 1.7402450606517608}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054743915621799755
        size_b: 0.041320761214048374
        thickness: 0.01749679800846774
        pose: {x: -0.08742479307756239, y: -0.03523317905878656, yaw: -3.0759482417151522}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04524579000041211
        size_b: 0.06789249960981125
        thickness: 0.01445784393459225
        pose: {x: 0.04336376496585592, y: 0.008317501022206852, yaw: -0.9999767809821667}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07273862117384736
        size_b: 0.061630824201822046
        thickness: 0.018263563028708938
        pose: {x: 0.10173566724442137, y: -0.1017146284837849, yaw: -0.11562488167087315}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.053680758943658126
        size_b: 0.05624903160035449
        thickness: 0.018523145611505507
        pose: {x: 0.10832348180702381, y: 0.05854672139609679, yaw: -2.040581041698049}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05028115658929643
        size_b: 0.07644859020732792
        thickness: 0.015293961546025374
        pose: {x: 0.017470209857901348, y: 0.06980080938346062, yaw: -0.11838968643643}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09772158828391064
        size_b: 0.04673908276777152
        thickness: 0.01700007872168179
        pose: {x: -0.1285949226794924, y: -0.04409986442188514, yaw: -1.281407944989245}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04674977522181799
        size_b: 0.04520623986913476
        thickness: 0.018257600936613293
        pose: {x: 0.12103852283974112, y: -0.07975353561597033, yaw: 0.4069503827368486}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06941040256519633
        size_b: 0.0524615725979652
        thickness: 0.01605350456684514
        pose: {x: 0.010144517032165706, y: -0.053619233548903605, yaw: -1.7171007764887698}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08060861376725292
        size_b: 0.06074366180108297
        thickness: 0.014493754499647817
        pose: {x: -0.029071962452412337, y: 0.04889164469461846, yaw: -1.8074952583991466}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.044859341568094145
        size_b: 0.09716541116957114
        thickness: 0.017676399229293982
        pose: {x: 0.00949625119346681, y: 0.10736235331771632, yaw: 1.1111443694064373}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05010924761809894
        size_b: 0.08680660868027013
        thickness: 0.016448825127455935
        pose: {x: -0.059152978872176035, y: -0.028453108709556585, yaw: -1.6421790006215036}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05224735365622117
        size_b: 0.053246890710367485
        thickness: 0.01988111663738285
        pose: {x: 0.06903202617481438, y: 0.08572066098002512, yaw: -1.344885882736415}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09183942603145251
        size_b: 0.057541933403467006
        thickness: 0.018544794431324674
        pose: {x: -0.08196228353135514, y: -0.11025501544092672, yaw: -2.4148458503110835}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05252330559575985
        size_b: 0.07063575957592827
        thickness: 0.017108109775974305
        pose: {x: -0.11041988101782278, y: 0.08467928654883028, yaw: -0.8460207828965336}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06724503127514
        size_b: 0.04705235214207561
        thickness: 0.018304690335424558
        pose: {x: 0.07060363042086246, y: 0.05289655602727325, yaw: -1.1594273627561298}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.041994148048430845
        size_b: 0.06590596295805747
        thickness: 0.017461041846754337
        pose: {x: -0.1030009881047597, y: -0.04332260755615183, yaw: -1.9011295941799986}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07624114415764102
        size_b: 0.049662622760267075
        thickness: 0.012442836356678255
        pose: {x: -0.05883036590319703, y: -0.04835008400989485, yaw: 2.0559297049343277}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07221525288982783
        size_b: 0.04112227843822762
        thickness: 0.012546557209975948
        pose: {x: -0.10897425859713464, y: 0.005891104489198329, yaw: -0.4582961094524953}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.046196568049772686
        size_b: 0.07183021762929384
        thickness: 0.011585026615654878
        pose: {x: 0.15667223242308978, y: 0.1024418800927516, yaw: -1.4830414992237169}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06673384633641882
        size_b: 0.05379066479102017
        thickness: 0.01820873975163592
        pose: {x: -0.11119596948301376, y: -0.10238629752138903, yaw: 0.0820205600315882}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05103260924695659
        size_b: 0.04275820174524232
        thickness: 0.014788378564641227
        pose: {x: 0.05767810434337331, y: -0.05473917507547808, yaw: 0.7545103468317871}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09939031370932738
        size_b: 0.08052390270698234
        thickness: 0.01515206194280583
        pose: {x: 0.14844670485039788, y: -0.08382291920216989, yaw: -2.65765190720099}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0562179268380877
        size_b: 0.05437110818029898
        thickness: 0.01869006427484052
        pose: {x: -0.044489769385726186, y: 0.06622856997751683, yaw: 1.5247024048710802}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09086221938670352
        size_b: 0.0489361716387614
        thickness: 0.015275082921745588
        pose: {x: 0.07924561274233763, y: -0.05006450713092114, yaw: -1.9827543330832877}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05658714520739154
        size_b: 0.08964177235912815
        thickness: 0.017996986625736802
        pose: {x: -0.08414799993150347, y: 0.11578966236099153, yaw: 1.1338898249548635}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08833519004206294
        size_b: 0.061507964056247394
        thickness: 0.012238427739016877
        pose: {x: -0.0014884644617302045, y: -0.08368356628757637, yaw: -2.9870139404267717}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0529829377974282
        size_b: 0.08062633453568682
        thickness: 0.010244350777409504
        pose: {x: 0.010915721139176549, y: 0.01539267669822389, yaw: 0.7407918999389493}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09084676471941833
        size_b: 0.04657223299119984
        thickness: 0.0110585136964629
        pose: {x: 0.08824588317577695, y: 0.040211295660230933, yaw: 0.8251280428290038}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08189691610864412
        size_b: 0.05464958780947004
        thickness: 0.01109063425929552
        pose: {x: 0.12791036444433454, y: -0.10211031822899674, yaw: -0.20434657559863112}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07489136730023042
        size_b: 0.055813714473179676
        thickness: 0.0174325662360856
        pose: {x: -0.1331159969505641, y: 0.04141568118269898, yaw: 2.8407188860284}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08550880389797956
        size_b: 0.06089369577844511
        thickness: 0.011051152289868159
        pose: {x: -0.04746447494014258, y: 0.03785277471883011, yaw: -1.8039691590760325}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08362718392351326
        size_b: 0.08984695868683715
        thickness: 0.01695952376412259
        pose: {x: -0.08953335682410712, y: -0.08879424847399994, yaw: -0.1977583919935788}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07610077202325051
        size_b: 0.09095094392123573
        thickness: 0.016073244048411175
        pose: {x: 0.03675302208105877, y: 0.03871169337553382, yaw: -0.08018627962199965}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07011411422553526
        size_b: 0.06680308555677184
        thickness: 0.019823268106652497
        pose: {x: -0.01739869567730684, y: -0.08310213403858399, yaw: -2.190722146337728}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0604676049009026
        size_b: 0.08185662222625284
        thickness: 0.014779734834021101
        pose: {x: 0.1582413144746392, y: 0.09733186979510575, yaw: -0.4555548535125231}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0789535259677729
        size_b: 0.04560406390049756
        thickness: 0.014480501108262607
        pose: {x: 0.08874245599757144, y: -0.05559733050814289, yaw: 0.6534302837383481}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08506062894775038
        size_b: 0.04894107755951198
        thickness: 0.014342109519682254
        pose: {x: -0.045949712005787235, y: -0.025498824563724112, yaw: -1.5077899635312095}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04534392399800655
        size_b: 0.045349976670566235
        thickness: 0.01041463741113151
        pose: {x: -0.04121735711363811, y: 0.08330813853909169, yaw: 1.6347888125885435}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06391852415339346
        size_b: 0.09452173323838292
        thickness: 0.010943106911914262
        pose: {x: -0.14916362352583137, y: -0.10097834735262098, yaw: 0.7427938613001035}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06840882867217224
        size_b: 0.05731277759182818
        thickness: 0.016227316753420887
        pose: {x: -0.12319491377564021, y: 0.06725455075973905, yaw: 1.2492385506454342}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044698078925202875
        size_b: 0.041752033505067225
        thickness: 0.01456042281741192
        pose: {x: 0.09379853345306252, y: 0.010874773874507887, yaw: 0.21419030375873183}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.04390815210200103
        size_b: 0.04640277922719541
        thickness: 0.010480070785355481
        pose: {x: 0.05354285661993824, y: 0.0914789504772423, yaw: 1.939401238280026}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07636611287334023
        size_b: 0.06031612300200154
        thickness: 0.018738901531894284
        pose: {x: -0.04843325795842385, y: 0.05694840757994557, yaw: -0.31357104086783094}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05965971932726669
        size_b: 0.09016499790997026
        thickness: 0.011150488380151263
        pose: {x: 0.11341836004554787, y: 0.11584516468495892, yaw: 1.0385577577438267}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054916411849474545
        size_b: 0.056014093343101284
        thickness: 0.019740439859419784
        pose: {x: 0.030476449270186723, y: -0.06880358179445245, yaw: 0.38920929109162206}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09164677164033591
        size_b: 0.09331553728716063
        thickness: 0.017330648130060147
        pose: {x: 0.11759986233984634, y: 0.006716726420280039, yaw: 2.5667317059513497}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05386542879609084
        size_b: 0.061408450260949016
        thickness: 0.01541106192084743
        pose: {x: -0.09309780141035363, y: -0.02403403500484602, yaw: 0.609301274077934}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06787417808136642
        size_b: 0.09276539987220694
        thickness: 0.014866865880895032
        pose: {x: -0.030175346330534175, y: -0.07719095187733378, yaw: -2.92962764126348}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0646421296943212
        size_b: 0.09703027429687616
        thickness: 0.010082104084529616
        pose: {x: -0.09118351653359115, y: 0.11715679719372685, yaw: -1.0970718395886112}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.052535220875563705
        size_b: 0.06451059881546584
        thickness: 0.01273364195590082
        pose: {x: 0.026229839954701933, y: 0.013112566270918391, yaw: -1.9361707273867885}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08090788971782796
        size_b: 0.04676910500587852
        thickness: 0.015178038940366078
        pose: {x: -0.1368213198797782, y: 0.09157211824673156, yaw: 3.136555899791749}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09632189581788414
        size_b: 0.06304755856997879
        thickness: 0.018391932332235742
        pose: {x: 0.0413578115273269, y: 0.007350195900256484, yaw: -2.0308986990288087}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05383592778599392
        size_b: 0.04439661542823874
        thickness: 0.012245725724671686
        pose: {x: 0.15399746121600869, y: 0.026034469748570155, yaw: 1.920699017206819}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07088951726775491
        size_b: 0.04586610659504766
        thickness: 0.018922820778997113
        pose: {x: -0.0013565394799811004, y: -0.0987482726667551, yaw: -2.622705990356789}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09012185246623863
        size_b: 0.08901370742348544
        thickness: 0.012216363357723997
        pose: {x: -0.10685446865454452, y: -0.06568731943481132, yaw: -2.0545722085185627}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060532818641947594
        size_b: 0.04622256668647179
        thickness: 0.014423415281067655
        pose: {x: 0.13990409678967733, y: -0.04510709366075305, yaw: 0.1064928719895355}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08059104895160285
        size_b: 0.05043735728805744
        thickness: 0.011353422893980492
        pose: {x: -0.14132141650797453, y: 0.023716883361767527, yaw: 2.8750161946571673}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08064243515529286
        size_b: 0.07245038133138462
        thickness: 0.016929615573903458
        pose: {x: -0.017500795030840594, y: 0.08348474900588781, yaw: 0.4889377778323367}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04265504471779694
        size_b: 0.049833882992490114
        thickness: 0.01389459483596902
        pose: {x: 0.14384993294060214, y: 0.10068562476935397, yaw: 1.9649713713657873}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08282872255213394
        size_b: 0.04063754860372859
        thickness: 0.015231003582061347
        pose: {x: -0.09606576130506912, y: -0.0621113965956044, yaw: -2.5112706671499425}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04408101850116238
        size_b: 0.054774311166607775
        thickness: 0.012327412719106277
        pose: {x: -0.12332448953381454, y: 0.01658649693584796, yaw: 2.078373684700976}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048317090878292626
        size_b: 0.0605438033620527
        thickness: 0.01956357281422566
        pose: {x: 0.14294440172741799, y: 0.026303371027139644, yaw: 3.1355624270343867}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06325669863605288
        size_b: 0.04902195820017765
        thickness: 0.012951542165659243
        pose: {x: 0.035979550010773104, y: 0.04446898640365837, yaw: 1.083169052991658}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07675507522331651
        size_b: 0.07430610335925139
        thickness: 0.012335894383084595
        pose: {x: 0.10852500796563155, y: -0.08611777451471223, yaw: 3.1027823221658073}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04131030278216462
        size_b: 0.08683341725258206
        thickness: 0.01161640102009306
        pose: {x: 0.13063109800848896, y: 0.10128676210345217, yaw: 1.9554753706175916}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04829614429860065
        size_b: 0.09409550319188875
        thickness: 0.012486420791258817
        pose: {x: 0.027364693670399287, y: -0.04468620958193996, yaw: -1.1792872569857158}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07550720035097244
        size_b: 0.09154155055772287
        thickness: 0.0192647693791581
        pose: {x: -0.030612557818820524, y: 0.0008282552764392881, yaw: -0.8328618110615262}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04887739308122271
        size_b: 0.0725318485604062
        thickness: 0.013625169005771568
        pose: {x: -0.015464523339933228, y: 0.09629811195066051, yaw: -2.4846558924301876}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07574288094375899
        size_b: 0.09837026615229083
        thickness: 0.011922691779128764
        pose: {x: -0.11660460325616483, y: 0.10690330983930299, yaw: -1.7748014039930755}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052000148006496966
        size_b: 0.06585910080477783
        thickness: 0.015040062828430869
        pose: {x: -0.10374726801710038, y: 0.03329421332083349, yaw: 1.4579056483873059}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06010467592255731
        size_b: 0.04904503689379761
        thickness: 0.015184985938030944
        pose: {x: -0.002904696182481653, y: -0.05984673476632209, yaw: 1.2069087664683238}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08789870990448558
        size_b: 0.05186290378817168
        thickness: 0.012132253119136077
        pose: {x: -0.04394281937495512, y: 0.05311831029436484, yaw: 2.850053889534337}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04728782782310771
        size_b: 0.09488933937750986
        thickness: 0.012946650578524675
        pose: {x: 0.046234491870814215, y: -0.10339690865328206, yaw: -2.780201909032232}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07161344199582087
        size_b: 0.06858280403949078
        thickness: 0.01611265358027323
        pose: {x: 0.06079575003871182, y: 0.09348117007993648, yaw: -1.5542123066794578}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05997910958894506
        size_b: 0.05979422386187323
        thickness: 0.013460932705580474
        pose: {x: 0.11110745286422116, y: -0.05615821584092258, yaw: 0.10024473990588989}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09235402915284308
        size_b: 0.06833677243670748
        thickness: 0.015612542304223785
        pose: {x: -0.07972855673351971, y: -0.054229416916007536, yaw: 1.9564814354612752}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.043784486335297634
        size_b: 0.07843005751617133
        thickness: 0.01682015574863593
        pose: {x: 0.07733608366988962, y: 0.020087499885841936, yaw: -2.7661817119592094}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05874831253258353
        size_b: 0.040417471494397686
        thickness: 0.011145802465245986
        pose: {x: -0.06613119749601054, y: -0.09834733899424683, yaw: 0.8388621196732311}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07888745119323326
        size_b: 0.09146608305330488
        thickness: 0.014045181727662975
        pose: {x: 0.11025991738776622, y: 0.0018334539264521499, yaw: -2.9078229861125475}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.059399332706558915
        size_b: 0.05377549463368522
        thickness: 0.013876641299360401
        pose: {x: 0.011862883641408112, y: 0.10032462920622684, yaw: -1.2134239669535294}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07714229501979433
        size_b: 0.041916287802717125
        thickness: 0.016280185228319255
        pose: {x: -0.007293543400194946, y: -0.04715938947422273, yaw: -2.0922051010835516}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07596012248285033
        size_b: 0.07540339336865881
        thickness: 0.019168231373685625
        pose: {x: 0.06421591588406877, y: -0.054911072993719015, yaw: -1.2766290647103085}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.097049392804439
        size_b: 0.08472638510631451
        thickness: 0.015094589427201464
        pose: {x: -0.12289112313247269, y: -0.036771626815371966, yaw: 1.140303420552871}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07844908781108492
        size_b: 0.09414081190289789
        thickness: 0.01830720402400675
        pose: {x: -0.10438847122195205, y: 0.07050827759140788, yaw: 1.4342370472615}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05702365274705008
        size_b: 0.05663959257481263
        thickness: 0.011647458000360525
        pose: {x: 0.061463603117703214, y: 0.06292461870093075, yaw: 1.9162020322784743}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08256249028844602
        size_b: 0.0514111923260874
        thickness: 0.016402177623420063
        pose: {x: 0.13008835274397626, y: 0.07696651511022565, yaw: 2.643756286519783}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0841546129049277
        size_b: 0.06968773070211046
        thickness: 0.014648757568813812
        pose: {x: 0.11308010790365977, y: 0.06678658753363703, yaw: 3.0252497315219316}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.060251316370224184
        size_b: 0.09304809697198066
        thickness: 0.010451640858724454
        pose: {x: -0.10832071354289334, y: -0.03409321216196726, yaw: 0.4582393364722521}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08028687258806452
        size_b: 0.0576111044847631
        thickness: 0.01842930588448987
        pose: {x: -0.09920217316016527, y: 0.08750491778224043, yaw: -0.19101123400579212}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.078697627291506
        size_b: 0.07024544152193161
        thickness: 0.01421206206564956
        pose: {x: 0.004158674749057567, y: 0.06686968492747256, yaw: -0.8783047774240935}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04391051623873829
        size_b: 0.06211946033960898
        thickness: 0.01365151731315577
        pose: {x: -0.13172898648964243, y: 0.02506342346287735, yaw: 2.0956030802862635}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07834222883868991
        size_b: 0.07452197301560518
        thickness: 0.01212129967223488
        pose: {x: -0.13445789594933227, y: -0.09710763121937689, yaw: 0.2705872615067908}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06965372462917897
        size_b: 0.09290493226788392
        thickness: 0.013142456531565141
        pose: {x: -0.003951740351037375, y: -0.0410114849632431, yaw: -1.317046647498226}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.072743642031007
        size_b: 0.0772420830994454
        thickness: 0.01348320896038333
        pose: {x: 0.1433691890623172, y: -0.07419659625201146, yaw: -0.6411005328887911}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05738311734104678
        size_b: 0.04304828364438423
        thickness: 0.01971103481558348
        pose: {x: 0.03815786487094924, y: -0.11174632228406518, yaw: -2.9754095744722786}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.047269887562200186
        size_b: 0.06071329143819096
        thickness: 0.01987972894699487
        pose: {x: -0.12012452237592144, y: 0.0053691394342050835, yaw: 1.1999511238586793}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.053840628033045276
        size_b: 0.0676658103108035
        thickness: 0.01507116603605731
        pose: {x: -0.05192280199097671, y: -0.10903953447198994, yaw: -2.2697860760660857}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06089812190143722
        size_b: 0.07760077800796855
        thickness: 0.012916770121781381
        pose: {x: -0.08489775357422609, y: 0.07128512821608199, yaw: 1.9456368139715163}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08652985080731543
        size_b: 0.059013951496099906
        thickness: 0.012283508254195994
        pose: {x: 0.022191621625339858, y: 0.08841586521674338, yaw: -1.0334974750751122}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05100531795178701
        size_b: 0.04562058701954905
        thickness: 0.01617403251902822
        pose: {x: 0.14250151073551018, y: 0.09020492242212064, yaw: -2.0532085367162}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07930156485483872
        size_b: 0.04978678164254177
        thickness: 0.011110023786718047
        pose: {x: -0.127795794419213, y: -0.06789371930278573, yaw: -1.6221557503269188}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08953961374462927
        size_b: 0.0446697376324939
        thickness: 0.01017403626007375
        pose: {x: 0.047791537457950756, y: -0.0907492244476491, yaw: -2.473355832420219}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040923922208485106
        size_b: 0.07970046419947908
        thickness: 0.01152586031773677
        pose: {x: 0.116141641929671, y: 0.011789530532874098, yaw: 0.3181296935450173}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.058513610085577636
        size_b: 0.04672315810580055
        thickness: 0.010229605689744261
        pose: {x: 0.06527809339283183, y: -0.005022748475020544, yaw: 1.6477414839567412}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04488913745592306
        size_b: 0.07722936458501453
        thickness: 0.01746332272477212
        pose: {x: -0.050607866507360044, y: 0.06066436486799834, yaw: -0.7582820946135991}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.046469229866904875
        size_b: 0.058594297616947774
        thickness: 0.010289179016422264
        pose: {x: 0.08895890063766113, y: 0.08769921143893192, yaw: 0.754717940977506}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04468019148215776
        size_b: 0.04931870206149016
        thickness: 0.013037933988497284
        pose: {x: 0.14943041045274716, y: -0.05925585021699284, yaw: 1.6875901809664873}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05140735569217964
        size_b: 0.0530266867141396
        thickness: 0.01738421429119923
        pose: {x: 0.01079976852546452, y: -0.07120660019146995, yaw: -1.0630289454980995}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06946690495369953
        size_b: 0.059229568609052666
        thickness: 0.013069643751394152
        pose: {x: -0.10720804982704332, y: 0.02181100972658495, yaw: 2.9772748694892917}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0544986731550233
        size_b: 0.08381465485022549
        thickness: 0.011986970188327183
        pose: {x: 0.046276765344480136, y: 0.013755732268196152, yaw: 0.8631988704161415}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05221463250806718
        size_b: 0.04463675674870534
        thickness: 0.010368510179940038
        pose: {x: 0.09692829959861218, y: -0.10667831563400046, yaw: -0.5530930483303891}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04337745896678108
        size_b: 0.040181808853237994
        thickness: 0.016098969264960343
        pose: {x: -0.03194879987609392, y: 0.11646453908318166, yaw: -1.1248048040745267}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.044187150296542174
        size_b: 0.08360340934698676
        thickness: 0.01749076203698321
        pose: {x: -0.05505081032148029, y: -0.05243269217788628, yaw: -3.124670805047156}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08749539172161765
        size_b: 0.061850849189922424
        thickness: 0.018362322538277635
        pose: {x: -0.012500944450477225, y: -0.025344578880931806, yaw: -0.36000971845122054}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06590602946012108
        size_b: 0.06748393610530345
        thickness: 0.013073615347606801
        pose: {x: -0.003037696995465189, y: 0.09547315030493783, yaw: 2.647421941959257}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06874828977144043
        size_b: 0.05259605573194839
        thickness: 0.015337799657219712
        pose: {x: -0.12354560349699668, y: -0.0900622404628939, yaw: -1.8818429266525123}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.043181433258800896
        size_b: 0.06668835003434229
        thickness: 0.01628905913050056
        pose: {x: 0.11435873963344415, y: -0.0004485027152908716, yaw: 2.4089798196510177}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.057098285706536765
        size_b: 0.08258497495033873
        thickness: 0.015428397783672209
        pose: {x: -0.10289253114242058, y: -0.017046346195118495, yaw: 0.8616111235287001}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05772873436358641
        size_b: 0.07527809982382484
        thickness: 0.012104215518729682
        pose: {x: 0.023135293116155142, y: 0.05755869106618122, yaw: -2.4539526456730063}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.059763814731485794
        size_b: 0.04722548796848667
        thickness: 0.010414765332506784
        pose: {x: -0.13290281736120768, y: 0.0575973541483506, yaw: 1.8591866100927499}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07669124153797388
        size_b: 0.040806571979700765
        thickness: 0.0197282683545667
        pose: {x: 0.15778538525666905, y: -0.01882798517856718, yaw: 1.402458964301232}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05252768385207468
        size_b: 0.06769055524276468
        thickness: 0.0161999389095455
        pose: {x: -0.05335044232128716, y: 0.07640315693520935, yaw: 0.39795265787006695}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05878577240371182
        size_b: 0.09277524620733822
        thickness: 0.010220312068016893
        pose: {x: 0.14183527042789038, y: 0.0879688789254921, yaw: -0.8522533972392901}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06575224591415188
        size_b: 0.05142520686093499
        thickness: 0.013796588873657298
        pose: {x: -0.0722167576914279, y: 0.014402054009685444, yaw: -0.3979969068794844}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05595064286232207
        size_b: 0.09210055116687299
        thickness: 0.01711328080917245
        pose: {x: -0.14680783957808097, y: -0.05258345821596558, yaw: 0.48673711423405175}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07620237253856944
        size_b: 0.055073386316803974
        thickness: 0.012820728682650048
        pose: {x: 0.1188041012949371, y: 0.02905389937326361, yaw: 0.6199499921483023}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08142530803014943
        size_b: 0.052058299591372176
        thickness: 0.018847419514409387
        pose: {x: 0.05683886090423296, y: 0.08957853906758168, yaw: 0.2620852666077078}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.099001599225488
        size_b: 0.05169001094540177
        thickness: 0.011019848432431126
        pose: {x: 0.09120591151970472, y: -0.07188051460528856, yaw: -0.4541405199019777}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05350443491595979
        size_b: 0.07164370409972279
        thickness: 0.017173633273289725
        pose: {x: -0.10840684184257146, y: -0.09262054217280949, yaw: 1.2447568895760783}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0697189699244472
        size_b: 0.06067877337648307
        thickness: 0.014932623015442868
        pose: {x: -0.033835546846140485, y: -0.06996559451746717, yaw: 1.2705791045697952}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057963740216429305
        size_b: 0.09463510630035198
        thickness: 0.011936087856589206
        pose: {x: -0.07763796661315286, y: 0.09767037080541122, yaw: 0.9509025511739138}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08447412251836417
        size_b: 0.05489169202288387
        thickness: 0.011471440634699947
        pose: {x: 0.10622035918670444, y: 0.02445850123152868, yaw: 1.4234942727130644}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06997082970240166
        size_b: 0.07795050820774155
        thickness: 0.012609988725543262
        pose: {x: -0.08640900390051949, y: 0.09646361277061755, yaw: 0.10557431096866532}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05145029775909416
        size_b: 0.08808652834693072
        thickness: 0.01561580038921984
        pose: {x: -0.03320411711439997, y: 0.026252530284187336, yaw: 1.9294485315922634}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04349825365374211
        size_b: 0.045970564887607104
        thickness: 0.015023294876040842
        pose: {x: 0.08932345504041841, y: -0.0472246268955325, yaw: -0.16812387296618692}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04418685404260729
        size_b: 0.06222001596968234
        thickness: 0.019807704879330593
        pose: {x: 0.0058636251176983345, y: -0.028113371358249137, yaw: 3.038546340039093}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0699662317455903
        size_b: 0.04793948344419725
        thickness: 0.01572856334414215
        pose: {x: 0.05741914249876853, y: -0.11011976711758434, yaw: 0.09422379644346845}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04288660414427273
        size_b: 0.06451025290316614
        thickness: 0.01954742595052812
        pose: {x: -0.13702777319161144, y: -0.10037575793170685, yaw: 0.4043875432121191}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07817596826056328
        size_b: 0.07823206691005302
        thickness: 0.011971146601851357
        pose: {x: 0.04722630231015551, y: 0.03757005946028916, yaw: -1.3205560696703564}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07606275587976
        size_b: 0.07681437033972893
        thickness: 0.010977476454602658
        pose: {x: -0.09021159916270824, y: -0.031358169971901065, yaw: 2.136353504123897}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06604589719793977
        size_b: 0.06770454566837909
        thickness: 0.018443789018030746
        pose: {x: 0.14983977350163644, y: -0.0852496015394824, yaw: -0.31154076076752224}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05935231400719915
        size_b: 0.09434282269209605
        thickness: 0.01608594901150362
        pose: {x: 0.06338912801898547, y: 0.1028792149034497, yaw: 1.7270185027769864}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044490261509884624
        size_b: 0.0475680395399025
        thickness: 0.018139792092686985
        pose: {x: -0.09505450246336718, y: -0.12076250143398198, yaw: -1.7840918510580237}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07157346634223805
        size_b: 0.09187094405395735
        thickness: 0.0125735103416288
        pose: {x: -0.03354443826137812, y: -0.08950752992675545, yaw: -2.6628769272834214}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040320249402282085
        size_b: 0.046839307860874514
        thickness: 0.019632928759267837
        pose: {x: -0.11602414936873802, y: 0.09759461119425672, yaw: -0.05838140614970255}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08282016462140551
        size_b: 0.07747384718613315
        thickness: 0.01179398961442758
        pose: {x: 0.09718314029952832, y: -0.009406287676314434, yaw: 1.2959710563459224}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09016436263015497
        size_b: 0.06608966183804771
        thickness: 0.013025839069090783
        pose: {x: -0.13452459658531796, y: -0.03992717579354414, yaw: -1.9582448343767382}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07776214372592719
        size_b: 0.07191665113989754
        thickness: 0.017754981469268034
        pose: {x: -0.06812167208015373, y: 0.007917488063990175, yaw: 1.3194134119048062}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06174593461181602
        size_b: 0.04858682928603618
        thickness: 0.013986148903769218
        pose: {x: -0.0042048573193364525, y: -0.0075224390157064835, yaw: 0.9107237259576575}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04526976931276193
        size_b: 0.06495421655578157
        thickness: 0.015056815674328629
        pose: {x: 0.10454748966145369, y: 0.01273865853538117, yaw: -1.1312274272135312}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05396339093868564
        size_b: 0.07279579502580635
        thickness: 0.012352864370484957
        pose: {x: 0.0450005609118245, y: 0.05126367553338182, yaw: 1.993889854027958}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05065584642980091
        size_b: 0.06453937485425044
        thickness: 0.018437792323495163
        pose: {x: 0.09382438351855701, y: 0.08631624435385671, yaw: 2.7995710269910328}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05548015801397689
        size_b: 0.06949844997832236
        thickness: 0.01800242066136811
        pose: {x: -0.14168182551875294, y: 0.03136934952098136, yaw: -1.2940454783026845}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04051779917989753
        size_b: 0.09320008373871821
        thickness: 0.011266779273678007
        pose: {x: 0.08092711440845293, y: -0.11608748189907395, yaw: -1.034637226517419}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06939268047700348
        size_b: 0.049683602754072194
        thickness: 0.010245393717731621
        pose: {x: -0.036508660485204736, y: 0.041367000987985486, yaw: -0.2808638610960612}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04496705179717128
        size_b: 0.05128294363924381
        thickness: 0.019988547546084673
        pose: {x: -0.05005752962929921, y: -0.06058431228795029, yaw: 0.3622577881740807}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06156664597167261
        size_b: 0.07301399094762666
        thickness: 0.01806510956926526
        pose: {x: -0.09700882141168526, y: -0.04566324743955458, yaw: -0.7654361207227525}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05582774309358124
        size_b: 0.05046508046293494
        thickness: 0.018755441909580867
        pose: {x: 0.11187485319435922, y: -0.07587822430308186, yaw: -3.0551175966440796}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08080481649761144
        size_b: 0.051288367736471746
        thickness: 0.012922059779488591
        pose: {x: 0.1420856877091334, y: 0.017208260523116387, yaw: 1.3405410235302204}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08657072392864792
        size_b: 0.06531086824150054
        thickness: 0.019932300003909442
        pose: {x: -0.10795001959344448, y: -0.056856021124837564, yaw: -1.851219298073265}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06999452220175234
        size_b: 0.06575340337825167
        thickness: 0.012713902550757966
        pose: {x: -0.13730790805884147, y: 0.08339185292193019, yaw: 0.4303449970722979}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08980156598023338
        size_b: 0.05124893294728323
        thickness: 0.010728828375770754
        pose: {x: 0.015394571524830952, y: 0.08637637256288805, yaw: 1.3051725351256582}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.061914659352744705
        size_b: 0.0849381380722416
        thickness: 0.015829841767584417
        pose: {x: 0.08522451863574412, y: 0.07219314837806673, yaw: -3.024715595182075}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05937306423932623
        size_b: 0.06088873080444861
        thickness: 0.018786848077434477
        pose: {x: 0.015848556919386192, y: -0.0002879133237756737, yaw: 1.719975968408808}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05228166073663716
        size_b: 0.050632972803985266
        thickness: 0.010665035755779918
        pose: {x: -0.01653116722472195, y: -0.0472371355843247, yaw: -0.45958890065921265}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07685829643244632
        size_b: 0.045782014037844335
        thickness: 0.01798847886097469
        pose: {x: -0.062276883699430505, y: 0.03944034983405867, yaw: -1.1926290939928101}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09990381519684405
        size_b: 0.0818184971233678
        thickness: 0.015878314363101192
        pose: {x: 0.10322616790890257, y: -0.07137081449728797, yaw: -3.0611437773252264}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05032308860101806
        size_b: 0.07739197213877055
        thickness: 0.01508807749167576
        pose: {x: -0.10179312642267266, y: 0.1008257251502028, yaw: 2.8937190283905503}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05142770099601022
        size_b: 0.08018630438550359
        thickness: 0.01290649904545454
        pose: {x: 0.10081455502186484, y: 0.03254642358234405, yaw: 0.6589685981123203}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04532539088689527
        size_b: 0.06660632706184388
        thickness: 0.017537344249659845
        pose: {x: 0.07665394974747322, y: 0.10930656302395805, yaw: -1.1401502540506607}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04183749137907876
        size_b: 0.06546671096400764
        thickness: 0.014453316690621023
        pose: {x: -0.06912026556404223, y: -0.060651915460332384, yaw: 2.157457535146918}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05076274113078442
        size_b: 0.05249237048033083
        thickness: 0.01258584000654312
        pose: {x: -0.12935709829086603, y: 0.0016638007330276872, yaw: 1.117728066265463}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08486245935820286
        size_b: 0.08212039207968087
        thickness: 0.013426205809465835
        pose: {x: -0.006643174280516223, y: 0.0027842013976580315, yaw: 2.181174345322554}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04319809884268833
        size_b: 0.0580253074917607
        thickness: 0.016780613637431246
        pose: {x: -0.011928692334967406, y: 0.08520132777852185, yaw: -2.0695886304469275}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09320639052684851
        size_b: 0.08478709866576806
        thickness: 0.015654179170132138
        pose: {x: 0.08119759525110795, y: -0.06044862712857621, yaw: 1.8581225716598242}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0585472341316331
        size_b: 0.04098192891941707
        thickness: 0.01464983015039172
        pose: {x: 0.1443082495709788, y: -0.04110249938388688, yaw: -2.586463467016262}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.060453980613337996
        size_b: 0.06812385815845716
        thickness: 0.011760427865385434
        pose: {x: 0.024273703334141083, y: 0.05799123912906107, yaw: 2.1324749172385733}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04836564554855076
        size_b: 0.04345810657759063
        thickness: 0.017246039964020125
        pose: {x: -0.017850467502880135, y: -0.0128424707386402, yaw: 2.8378134246881537}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.052840162416148403
        size_b: 0.09377252509635765
        thickness: 0.014820463124517274
        pose: {x: 0.04734134337129106, y: -0.0025512930315450266, yaw: -0.9711999167469756}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0962392352083564
        size_b: 0.0532322235013587
        thickness: 0.01850696871050525
        pose: {x: -0.10683773331240765, y: 0.027986843067806855, yaw: -0.6471027620391645}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04888709504062741
        size_b: 0.04397831720533263
        thickness: 0.01144560159061133
        pose: {x: -0.14884184847170742, y: 0.00014150232107645877, yaw: -2.0090560502125703}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06549638143627401
        size_b: 0.09559165487449164
        thickness: 0.013836170045720237
        pose: {x: 0.021448478132651688, y: -0.09260794751725095, yaw: -1.1392695213696498}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06768317284859332
        size_b: 0.0429308496537907
        thickness: 0.01755718102578568
        pose: {x: 0.11940491883024293, y: 0.09475954441539178, yaw: 1.452598606760552}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.056435609998398514
        size_b: 0.05370726868438271
        thickness: 0.01835538128329612
        pose: {x: 0.0981955551596497, y: -0.08568722945524579, yaw: -2.9823179259852313}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04788913509122595
        size_b: 0.08073503124897038
        thickness: 0.012955522288332934
        pose: {x: -0.00601765138020699, y: 0.10992053109381766, yaw: -1.3841876009488352}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06398241954638118
        size_b: 0.047986557871086875
        thickness: 0.01816436504672898
        pose: {x: 0.10579486122833867, y: -0.10739046375389166, yaw: 2.146123873540718}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07635967967725679
        size_b: 0.09811500052002475
        thickness: 0.013325155465326144
        pose: {x: -0.05837499034434554, y: -0.07524914229473081, yaw: 0.8280821845990882}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04792017620475632
        size_b: 0.054608520199692916
        thickness: 0.01658597171528707
        pose: {x: -0.13495010564158624, y: 0.047381593201349825, yaw: -3.1379796191933305}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06323845915428039
        size_b: 0.08108495417470166
        thickness: 0.014333709787682117
        pose: {x: -0.08801165962053609, y: 0.09821341407753237, yaw: 0.6979787318717694}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08780419520336047
        size_b: 0.0753192875699649
        thickness: 0.01865620745696662
        pose: {x: 0.07856908635356216, y: 0.08249676785214075, yaw: -2.563786927181196}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040169363816150466
        size_b: 0.0445249602500304
        thickness: 0.015894787546590492
        pose: {x: -0.14265718189438048, y: -0.02817298084615502, yaw: -1.6901446066896437}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.049809432019498445
        size_b: 0.0757306049845236
        thickness: 0.011112794949347542
        pose: {x: -0.15441030542719736, y: 0.12530779421821203, yaw: 1.0479460678785433}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08574916719493196
        size_b: 0.055165317249680074
        thickness: 0.01113705338556973
        pose: {x: -0.049312655509700154, y: 0.0203250734773735, yaw: 2.31408380818913}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07703177201258843
        size_b: 0.06831332729173259
        thickness: 0.010791370859252396
        pose: {x: 0.0774290388260048, y: -0.03200128900091723, yaw: -1.8380041331114012}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.043086688432772
        size_b: 0.09348632092083725
        thickness: 0.012287648825089068
        pose: {x: -0.027353377719549432, y: 0.0890913304202845, yaw: 1.023976754425111}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0646434802512604
        size_b: 0.06594381555623795
        thickness: 0.01368002869922094
        pose: {x: -0.0169798812546455, y: -0.09481014116837949, yaw: -2.5443275639190124}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09924970810256234
        size_b: 0.08139188096103786
        thickness: 0.0102326688799641
        pose: {x: -0.06185282722591402, y: -0.05594446712236198, yaw: -1.937231898318696}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08885468718589763
        size_b: 0.056122567440908114
        thickness: 0.012393767593825787
        pose: {x: 0.058643596438383266, y: 0.023689021848924935, yaw: 0.8096595023255033}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07114196052004818
        size_b: 0.0507416461595253
        thickness: 0.014870691993713258
        pose: {x: -0.13491924178250342, y: -0.04288450386521318, yaw: -0.5501891152822407}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.083441566503476
        size_b: 0.049626309410120556
        thickness: 0.010321774723253685
        pose: {x: 0.13496836289424644, y: -0.08931351812186505, yaw: -2.433643108861139}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08184200847768526
        size_b: 0.043601795777241846
        thickness: 0.019816369110222942
        pose: {x: 0.07570487339054202, y: -0.07898300267563713, yaw: 0.5233453801641836}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08709051704445606
        size_b: 0.04498561474285298
        thickness: 0.016479275070452954
        pose: {x: -0.07804221779963741, y: 0.06725276815903905, yaw: -1.2480222569473711}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05331355693337683
        size_b: 0.04290024145910142
        thickness: 0.019286504518670276
        pose: {x: -0.1421258276729189, y: 0.10048913698439432, yaw: 0.04676803096601345}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07424607666675953
        size_b: 0.04178760670512623
        thickness: 0.01964049605529519
        pose: {x: 0.0014135683735182758, y: -0.08998914950286437, yaw: -2.769091702566748}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05946990082833296
        size_b: 0.06622409320623707
        thickness: 0.014012026919489903
        pose: {x: -0.13965321755173704, y: -0.07197989002563876, yaw: -1.1923025335623076}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04532821873681161
        size_b: 0.08706894914445643
        thickness: 0.014306247886942406
        pose: {x: -0.08610274331602846, y: 0.0957244463673757, yaw: -2.118159611393022}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08777721788245398
        size_b: 0.07086334688765097
        thickness: 0.01455421879608423
        pose: {x: -0.07438739266298856, y: 0.02004035231761181, yaw: -1.384260519282995}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04011081537227241
        size_b: 0.04341335863597927
        thickness: 0.014498359260870912
        pose: {x: 0.00352552938666878, y: 0.07104476707740434, yaw: 0.47480107874709176}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08087488214204577
        size_b: 0.07857885262558632
        thickness: 0.014401617865007151
        pose: {x: 0.12427336782014145, y: -0.07300416566840989, yaw: -2.861701946682731}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06896942973056527
        size_b: 0.04633961449468535
        thickness: 0.013277762728430148
        pose: {x: 0.11077358358183195, y: 0.03947536313044303, yaw: -0.11596350263385435}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09635276171019568
        size_b: 0.058562306498326396
        thickness: 0.019244393969773062
        pose: {x: -0.07706963318657212, y: -0.07571421794151063, yaw: -1.14973191633295}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04047061924591961
        size_b: 0.043334169314403585
        thickness: 0.01941750776210674
        pose: {x: 0.021011336384599733, y: -0.0244387832551929, yaw: 1.0752300410460673}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06040454515459827
        size_b: 0.05034727258203892
        thickness: 0.015968764191643694
        pose: {x: 0.10915114011311192, y: 0.060860745362725344, yaw: 0.3993070514937531}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06970697639607049
        size_b: 0.07402050300470926
        thickness: 0.013731912416318187
        pose: {x: -0.08744198144392672, y: -0.07042224884278442, yaw: 0.8045646070804122}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06134837726619026
        size_b: 0.056770507096932654
        thickness: 0.0195231172204295
        pose: {x: 0.047528612724904246, y: -0.00237592832366626, yaw: -0.1801530414742576}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07733536959497612
        size_b: 0.06557328086664488
        thickness: 0.016540962377514765
        pose: {x: -0.15220904904741586, y: 0.005299154252281252, yaw: -1.555500082989138}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.048342714354495823
        size_b: 0.08408700063908474
        thickness: 0.010077482785720956
        pose: {x: -0.12727809562863418, y: 0.07997723671065296, yaw: 0.4419275320180973}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06479377974473521
        size_b: 0.04947881465096396
        thickness: 0.012827558572320808
        pose: {x: 0.03258072871696113, y: 0.0994789599828926, yaw: 2.172535930101941}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.048281531247756596
        size_b: 0.06780281715664138
        thickness: 0.014862731820110161
        pose: {x: 0.13940959643951514, y: -0.09644506559782995, yaw: 1.9825262123782306}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09102401040548794
        size_b: 0.04904701609005022
        thickness: 0.01243528962294695
        pose: {x: 0.017168130694140082, y: -0.11103280459063458, yaw: -2.934490181512187}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06806679425723877
        size_b: 0.04731723525266516
        thickness: 0.01595971611258838
        pose: {x: -0.06931375721747174, y: 0.05167457528180108, yaw: -0.2606887174157877}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.043401247321019354
        size_b: 0.08777974580695547
        thickness: 0.014262800473958125
        pose: {x: 0.03986348810301704, y: 0.0008225136767399388, yaw: -2.7302841308751358}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07678510498153038
        size_b: 0.04853637398403083
        thickness: 0.017809967594550544
        pose: {x: -0.03660730665914669, y: 0.11350481729116013, yaw: 2.9729282708004012}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06956075611405317
        size_b: 0.06736875327238895
        thickness: 0.010137464644532758
        pose: {x: -0.14035657049499733, y: 0.03267562676767574, yaw: -2.995925429305279}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05956769401901424
        size_b: 0.08335891462751184
        thickness: 0.01884367074242998
        pose: {x: -0.015306035619878311, y: -0.08461378850443238, yaw: -0.6837516916426964}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.057452162715315815
        size_b: 0.09876925819750626
        thickness: 0.01748854590692033
        pose: {x: -0.10966252542809347, y: -0.0714465820642525, yaw: 0.01928070738678045}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08002244305994777
        size_b: 0.04702092084673225
        thickness: 0.017261187494891382
        pose: {x: 0.11761964408849265, y: -0.06545882407430172, yaw: 1.359112166841685}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04813215401522536
        size_b: 0.048980417829324906
        thickness: 0.017023977977674527
        pose: {x: 0.14038331679688018, y: 0.03364060514915787, yaw: -1.2455265866998748}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06074166654998634
        size_b: 0.05211339561826649
        thickness: 0.013915345144459846
        pose: {x: 0.036659194711485016, y: -0.09124539536815068, yaw: 0.806483275273091}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04057683937929147
        size_b: 0.08470189089555805
        thickness: 0.011831464750229987
        pose: {x: -0.08114033546723959, y: 0.0990416602870253, yaw: -2.5733250131453076}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06398815461255364
        size_b: 0.06352518547405776
        thickness: 0.019310894358616864
        pose: {x: -0.08321442761614785, y: -0.06307600324740854, yaw: 0.5029692828872583}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05410077647530595
        size_b: 0.07746562262047368
        thickness: 0.014793403204135067
        pose: {x: 0.10113574090592806, y: 0.08867369345453777, yaw: 2.569954726022318}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04398518253051829
        size_b: 0.09083482119013638
        thickness: 0.012354963536801308
        pose: {x: 0.010152596207107845, y: -0.0568219142241697, yaw: -0.7973023932556651}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.041796052329949325
        size_b: 0.08125565204246868
        thickness: 0.010346224885448752
        pose: {x: 0.14508421518095724, y: -0.10202369386050165, yaw: -0.030275195663500565}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07077276064243909
        size_b: 0.07887530408406299
        thickness: 0.011467271928672395
        pose: {x: 0.11597796147977676, y: 0.0027825050642587, yaw: -0.45063437949775365}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09958989620790902
        size_b: 0.09490753242097799
        thickness: 0.01504994583700811
        pose: {x: -0.08921600065158578, y: 0.0692034973596217, yaw: -2.2654556407969535}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04348429862795407
        size_b: 0.0786976359353441
        thickness: 0.012636391314968218
        pose: {x: 0.04626789540205509, y: -0.09780759160161273, yaw: -2.7349153756211697}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07146745291238987
        size_b: 0.08243754576735254
        thickness: 0.01708721574092199
        pose: {x: -0.14043394356833633, y: -0.016020868907225497, yaw: -1.306168746449038}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07313034579293942
        size_b: 0.09304407045280996
        thickness: 0.01648110389259963
        pose: {x: 0.028524261581265392, y: 0.039639487453845296, yaw: -1.5696248844288199}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09991936746864255
        size_b: 0.05818104825942956
        thickness: 0.011376258728722862
        pose: {x: -0.13081625096508653, y: 0.02630288339408851, yaw: 1.47678150915785}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05398458774904412
        size_b: 0.068933872109749
        thickness: 0.011216669217214002
        pose: {x: -0.024504880757012737, y: -0.11152666549627602, yaw: 1.4684865122056125}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05613580759942665
        size_b: 0.0771156744191289
        thickness: 0.014240174397800856
        pose: {x: 0.03006150716795336, y: 0.018834830051177753, yaw: 2.476543123554648}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04768050397475036
        size_b: 0.052811358778360185
        thickness: 0.014850240680954854
        pose: {x: -0.022059147704948934, y: -0.038666331243005475, yaw: -0.9803683034323658}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05705527244917853
        size_b: 0.0960859064318951
        thickness: 0.014448398518577609
        pose: {x: 0.12945103555592632, y: 0.06434155418908427, yaw: -0.6035292655197697}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09199583487908594
        size_b: 0.07724775636797408
        thickness: 0.015859630744600787
        pose: {x: 0.050781573125092405, y: 0.10690347296515201, yaw: -0.9419363320261134}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0404980018116137
        size_b: 0.0702084534027268
        thickness: 0.016996999157943723
        pose: {x: -0.08097356583173297, y: 0.00042063620268234514, yaw: -1.8929488397487957}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09030124033987384
        size_b: 0.0667155839510753
        thickness: 0.016050412704933285
        pose: {x: 0.048924412345319856, y: -0.07809878674326712, yaw: 1.2104463022643435}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08003238841807347
        size_b: 0.06430657428235682
        thickness: 0.018924513399747454
        pose: {x: -0.13683971700185532, y: -0.06846557855115072, yaw: 2.806503173287563}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09653770347208918
        size_b: 0.08674589779225025
        thickness: 0.013073500035621704
        pose: {x: -0.048087246546909684, y: -0.06855427363474495, yaw: -2.1360160981045286}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09996439597366204
        size_b: 0.05524347406453294
        thickness: 0.01164483047956178
        pose: {x: 0.11124984459989137, y: 0.08398527816685847, yaw: -0.0009887337993581546}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0728737154832709
        size_b: 0.08937046657187313
        thickness: 0.01008928132762367
        pose: {x: 0.1320812477030707, y: -0.07985165019674936, yaw: -0.014826815052668252}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07667953028919837
        size_b: 0.0770894541814296
        thickness: 0.013773668688958822
        pose: {x: 0.06995188003929059, y: -0.01160116178622772, yaw: 1.0007588196833082}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07380960755099898
        size_b: 0.054313967088022615
        thickness: 0.015566170744426984
        pose: {x: 0.015874633630374363, y: -0.10864819593396902, yaw: -0.09972139944425251}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08613751419378415
        size_b: 0.08342817991130905
        thickness: 0.016631303828195595
        pose: {x: -0.009044718393758228, y: 0.03401868366139835, yaw: 1.503439411645041}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07893129149193703
        size_b: 0.0944615398858381
        thickness: 0.010018614908653668
        pose: {x: -0.13650634849175877, y: 0.0016291750162051866, yaw: 0.5622872171441524}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.058404625014698563
        size_b: 0.0876140670887446
        thickness: 0.015528412862358742
        pose: {x: -0.10078087914740952, y: 0.0897444666313415, yaw: -2.095740564822708}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05287121171315524
        size_b: 0.05855724083525361
        thickness: 0.019273576730076864
        pose: {x: -0.1410978256379974, y: -0.09615785908847144, yaw: -1.5926936771342144}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07544798772459724
        size_b: 0.04098555124364832
        thickness: 0.01941484309242401
        pose: {x: -0.09757360897311827, y: 0.02198534585993206, yaw: -3.0511297409459326}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06819752689613376
        size_b: 0.040902238123650375
        thickness: 0.012652274685797117
        pose: {x: -0.1404740632152345, y: 0.08129977596633098, yaw: 0.7090734039519768}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08953318759346901
        size_b: 0.09702058507142743
        thickness: 0.014346254145153899
        pose: {x: 0.03856364457384101, y: 0.09962952949757561, yaw: -2.9088804584860775}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04301471851556993
        size_b: 0.052400602539420575
        thickness: 0.016379709597818305
        pose: {x: -0.06604892532796458, y: 0.08009017772176844, yaw: 0.2907424232220621}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07136646043551084
        size_b: 0.0648888108508121
        thickness: 0.018533692403624336
        pose: {x: 0.09972655905089564, y: 0.011271711100714787, yaw: 2.4231634978667786}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.044640167701023394
        size_b: 0.05391002747933992
        thickness: 0.01903069528773039
        pose: {x: 0.00781771774568965, y: -0.08659568317244626, yaw: -2.2135721955017953}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08106612273651936
        size_b: 0.054992150657975414
        thickness: 0.016674288682283198
        pose: {x: 0.12383322180812598, y: 0.10157508714908212, yaw: -1.199864464511214}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05234269319175756
        size_b: 0.04618180357506064
        thickness: 0.010623105889428469
        pose: {x: 0.03287128233338027, y: 0.025517190168877796, yaw: 2.4774015856020686}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04405731595228997
        size_b: 0.09014606415617316
        thickness: 0.013698878002211675
        pose: {x: 0.09999143202254332, y: -0.05586616280380316, yaw: 1.562370662998772}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09668272918567067
        size_b: 0.05232730544751049
        thickness: 0.018613408773912567
        pose: {x: 0.006578226956408584, y: -0.00900236985062533, yaw: -0.8083107844306241}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07032565616076257
        size_b: 0.0981260673219526
        thickness: 0.017277985488138005
        pose: {x: -0.06091558627772392, y: 0.07348188335065114, yaw: 1.0118024971525292}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04291833465887637
        size_b: 0.07862026393348442
        thickness: 0.018336783951738767
        pose: {x: 0.049342146819260385, y: -0.07173840771841074, yaw: -1.1540511026250586}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04940664958942857
        size_b: 0.04258994762263383
        thickness: 0.014534670908442255
        pose: {x: -0.11055491554890158, y: 0.015621483504190875, yaw: 0.4801890358007026}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0704114278651062
        size_b: 0.0460340105708272
        thickness: 0.017436617609060453
        pose: {x: -0.08623065965672062, y: -0.0904740404532833, yaw: 1.1667845290697603}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06182172028014841
        size_b: 0.04104963104451398
        thickness: 0.016586380168200073
        pose: {x: 0.13860999350702427, y: -0.08806154509466987, yaw: -2.679285382429775}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06102693999483483
        size_b: 0.04120873564371976
        thickness: 0.013669409611006426
        pose: {x: 0.011560763795180257, y: -0.10550133781506019, yaw: -0.34867964825194475}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08305699371143918
        size_b: 0.08314778628022301
        thickness: 0.013430703310825493
        pose: {x: 0.12889149132822822, y: 0.09652250625391515, yaw: -1.083473625580091}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09388669379814185
        size_b: 0.045489066234857836
        thickness: 0.01409084989428237
        pose: {x: 0.10825315027057528, y: 0.011869883637262435, yaw: 0.939124800036538}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05745957480285965
        size_b: 0.040215905412380716
        thickness: 0.018977751639599534
        pose: {x: -0.03695359890046396, y: -0.0062784272774327465, yaw: 2.1696677668251425}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0468694038716945
        size_b: 0.0678926987618989
        thickness: 0.014601056700096033
        pose: {x: -0.10997718705348997, y: 0.0372427482223634, yaw: -0.35767191258194986}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08567153593143499
        size_b: 0.07922358971460329
        thickness: 0.01176573537482052
        pose: {x: -0.014596241751196393, y: 0.09399046303951172, yaw: -1.3810989832706377}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06633962981183565
        size_b: 0.06179605921279635
        thickness: 0.01715754596889171
        pose: {x: -0.08394479516463184, y: -0.056569510453384736, yaw: -1.2969575458088565}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.040911103559313204
        size_b: 0.05691081374316063
        thickness: 0.014504244791922218
        pose: {x: 0.06167424357083612, y: -0.06999753297198627, yaw: -0.8494631353276163}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08832451051542423
        size_b: 0.06491862445956736
        thickness: 0.013684655069307987
        pose: {x: 0.11050269939560256, y: 0.0931395820913577, yaw: 2.902035283383692}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05254845243272284
        size_b: 0.04010642303570414
        thickness: 0.013767587763673825
        pose: {x: 0.105991327082855, y: -0.09394326504431734, yaw: 2.301804702907762}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04742350833904568
        size_b: 0.056530306997169655
        thickness: 0.013403504315375224
        pose: {x: 0.011558571829171582, y: -0.04127815466973443, yaw: -0.5244366319014451}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04031271582254577
        size_b: 0.059422210932038116
        thickness: 0.011169902597571495
        pose: {x: -0.15639620809822136, y: -0.07125574776793207, yaw: 2.914046814442247}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05532179813523529
        size_b: 0.06363666627510135
        thickness: 0.015047687288952168
        pose: {x: 0.03389910275242991, y: -0.09399906898996929, yaw: 0.7050453138358885}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.079566926648343
        size_b: 0.07974223848931473
        thickness: 0.01318292470983706
        pose: {x: -0.10816475120349588, y: 0.013713215330227818, yaw: -0.3765726555396345}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08489603058871847
        size_b: 0.05247024930637294
        thickness: 0.012232087082652502
        pose: {x: -0.08241701610121725, y: -0.0801585191052076, yaw: 0.2800511163542194}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08431391831987393
        size_b: 0.05023083945981723
        thickness: 0.016858699557581996
        pose: {x: 0.1328371989009203, y: 0.03728774730431511, yaw: -2.9815366772657113}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06747504255580825
        size_b: 0.07915746968761309
        thickness: 0.010497925077789978
        pose: {x: 0.08995528538012196, y: -0.02476760497624729, yaw: 2.7790407236482926}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04595953772127487
        size_b: 0.04276397912167157
        thickness: 0.010387319007329015
        pose: {x: -0.1265546941297762, y: 0.09115335039979791, yaw: 2.3880468869769302}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06450202891131855
        size_b: 0.05661521407845413
        thickness: 0.014312885858380637
        pose: {x: -0.0053144223884624975, y: 0.0862834628251011, yaw: -1.2115438681858792}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06444404541790281
        size_b: 0.05056416970971794
        thickness: 0.011729446243692196
        pose: {x: 0.06226138739432477, y: 0.10365941634857981, yaw: 1.0938513007666018}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.071879986357245
        size_b: 0.05898515978244338
        thickness: 0.018886965141322716
        pose: {x: -0.02695983850018005, y: 0.023498523391821957, yaw: -0.8935954824761847}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0966701278116853
        size_b: 0.060983466465437855
        thickness: 0.018923812461085862
        pose: {x: 0.027796244566465206, y: 0.003616311206578987, yaw: 2.932711127719384}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0699571549109554
        size_b: 0.05601450714532784
        thickness: 0.016584290872444576
        pose: {x: -0.06020755792994831, y: -0.026739043035695437, yaw: -1.2156589430781093}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05373584225371328
        size_b: 0.08828749073243167
        thickness: 0.012088618324692792
        pose: {x: 0.1540465746358489, y: 0.10789785800754381, yaw: 1.5178262117499095}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04331672172023953
        size_b: 0.05376934088801193
        thickness: 0.012703110156055878
        pose: {x: 0.15370700601888523, y: -0.035434169008171396, yaw: 2.350587309783407}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09357856907800777
        size_b: 0.0471692849702604
        thickness: 0.01763354655280914
        pose: {x: -0.002323528761460719, y: 0.0847585999072567, yaw: -2.720038361776413}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05877492280190834
        size_b: 0.085729754215011
        thickness: 0.010804722027415493
        pose: {x: 0.0789210207679468, y: 0.052973663343795746, yaw: -1.8327117970941853}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07101767787065733
        size_b: 0.06536348781050597
        thickness: 0.01723238839544442
        pose: {x: -0.09086727678271436, y: -0.09714884325881315, yaw: 1.4941231350807112}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09432347297024912
        size_b: 0.07500707617357522
        thickness: 0.01602428893098611
        pose: {x: 0.05391473013639131, y: -0.07660109971340676, yaw: -2.9626336531346835}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.061682835160643115
        size_b: 0.08303371788583404
        thickness: 0.015472141090537773
        pose: {x: -0.11852298843098308, y: 0.07146573254430566, yaw: -0.40671233727839073}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06023259008749133
        size_b: 0.0991200942391848
        thickness: 0.013778346865691887
        pose: {x: 0.10579301312782888, y: -0.10441331833410723, yaw: 0.5521229321131864}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0756355509631216
        size_b: 0.05730043549355684
        thickness: 0.011140122526597325
        pose: {x: -0.1317711913495549, y: -0.05235367293489558, yaw: -1.6210057132517686}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09069970950085039
        size_b: 0.05474757050754743
        thickness: 0.01054843542859147
        pose: {x: -0.009335188414885454, y: 0.048822545619071206, yaw: 2.7655230286199766}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05170867021987555
        size_b: 0.06715076179355349
        thickness: 0.018910909162198224
        pose: {x: 0.06258616403727635, y: -0.0396228817403986, yaw: -2.0448308344873567}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0749628552453108
        size_b: 0.056611471790899946
        thickness: 0.010978322488819985
        pose: {x: -0.0568217283226017, y: 0.013679331491274732, yaw: -1.549365972781995}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0747194088312588
        size_b: 0.04603356892894054
        thickness: 0.011742429653038258
        pose: {x: -0.08337591755473428, y: 0.07627967483755499, yaw: -1.7280352815565718}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048008352970934205
        size_b: 0.07747750239417633
        thickness: 0.018987030278069614
        pose: {x: 0.07698793656388855, y: 0.062424333125742665, yaw: -0.30722314773036086}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07259751009337521
        size_b: 0.05554520006461345
        thickness: 0.017130390394125027
        pose: {x: -0.003871368894499211, y: -0.06614429754076452, yaw: -1.1489217872746122}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.060815923962085856
        size_b: 0.05801909308152334
        thickness: 0.010120980685985466
        pose: {x: -0.13186624308652958, y: 0.0996120887533255, yaw: -2.829785413715009}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0446503098408241
        size_b: 0.04383009776436859
        thickness: 0.011834385661326696
        pose: {x: 0.14334329027275097, y: -0.03758251876082487, yaw: 1.9134160954616073}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06197540363692945
        size_b: 0.0639129043529828
        thickness: 0.016609136840612982
        pose: {x: 0.014323311891878715, y: -0.014166557199886881, yaw: -0.1291861274657804}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06219419956797363
        size_b: 0.09129279463725892
        thickness: 0.019998922739131522
        pose: {x: -0.06735958440203525, y: -0.09074743231247913, yaw: -0.8233293336384606}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08373341590945027
        size_b: 0.0889061221762591
        thickness: 0.012283153023130277
        pose: {x: -0.06086987893631862, y: -0.010017854573969864, yaw: 1.6473348458762596}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07243996563645141
        size_b: 0.06260451144138467
        thickness: 0.010481666205973107
        pose: {x: 0.06242593360952384, y: -0.09129346114169527, yaw: -0.23352104720223155}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08604526734479431
        size_b: 0.04709216694013298
        thickness: 0.014953164837769487
        pose: {x: 0.12790269536558627, y: 0.04034923662381559, yaw: 2.8522872021592347}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08411768174219468
        size_b: 0.07930672254254459
        thickness: 0.013939181536591457
        pose: {x: 0.025049655060509518, y: 0.0960376943048045, yaw: 1.3211783178825929}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04090438283588048
        size_b: 0.04492703208705666
        thickness: 0.019480119319266784
        pose: {x: -0.13421613149217654, y: 0.10678251678695488, yaw: -2.8885517656394732}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07939550133907188
        size_b: 0.04720946740153272
        thickness: 0.01446160420365145
        pose: {x: -0.100303037164361, y: 0.05881154981258491, yaw: -2.2608436422688456}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0909965292101659
        size_b: 0.07550181137233958
        thickness: 0.0156866098995226
        pose: {x: -0.08395747492519871, y: -0.08329506723318406, yaw: 0.20038374829587902}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05629791504481503
        size_b: 0.08711680702876706
        thickness: 0.015495330269296021
        pose: {x: 0.07696141862830833, y: 0.06893620234409026, yaw: 2.490003872621111}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05279402554105577
        size_b: 0.07007496227672277
        thickness: 0.01852629909261408
        pose: {x: -0.13924971162307564, y: -0.014701840592480503, yaw: -0.027712027165588626}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057096013385626296
        size_b: 0.061201682498019445
        thickness: 0.017745686544894904
        pose: {x: 0.0417216264465434, y: -0.06257631792888217, yaw: 2.4343206902663246}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04749055859197684
        size_b: 0.04289284290393505
        thickness: 0.013638283455398541
        pose: {x: -0.01887244161177795, y: -0.036885459929919706, yaw: -3.0407467863357684}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.042401627660082195
        size_b: 0.05220615592910085
        thickness: 0.013189686310917754
        pose: {x: 0.10096430729589342, y: 0.021055114406861503, yaw: -1.0597255375526045}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05839203226537919
        size_b: 0.06094094603628797
        thickness: 0.015899771581771315
        pose: {x: 0.14628557250358268, y: 0.09094221547375661, yaw: -0.9652122110680348}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07577757206148691
        size_b: 0.0779106444952303
        thickness: 0.018961900032542542
        pose: {x: 0.02141532079910874, y: 0.0634374529852833, yaw: 1.3192845883654174}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0978699542801976
        size_b: 0.04317551708111267
        thickness: 0.01598326959205735
        pose: {x: -0.08280801965168434, y: 0.08264604780007473, yaw: -0.6108754893667894}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07934573242540509
        size_b: 0.07449132253673837
        thickness: 0.01944922942224423
        pose: {x: 0.12036115683604845, y: -0.07481445092363401, yaw: 2.881540399851753}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04119117036531959
        size_b: 0.068781170423672
        thickness: 0.014059419118844056
        pose: {x: 0.03456118905839378, y: -0.10304002291030825, yaw: 0.3112091968132398}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04514194365241673
        size_b: 0.09728844755657756
        thickness: 0.011565548018210348
        pose: {x: 0.05428230436736764, y: 0.1075407242221896, yaw: -1.7308754472586603}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0720292199694452
        size_b: 0.08041308038272837
        thickness: 0.014454501881200087
        pose: {x: -0.025253658243795607, y: 0.02218685962391942, yaw: -0.8282369005775059}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0707880637445152
        size_b: 0.08707199279335429
        thickness: 0.013929001978681643
        pose: {x: -0.09346764843894947, y: 0.07724724091629673, yaw: -0.995071890525351}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04468661349933248
        size_b: 0.09214394486880076
        thickness: 0.01253801586530114
        pose: {x: 0.1118456466333421, y: 0.019335283994882796, yaw: 1.0323960717007186}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04681928984448986
        size_b: 0.06335721403766059
        thickness: 0.016596987547398426
        pose: {x: 0.02695163803656364, y: -0.031134460288237187, yaw: -0.8242280257998056}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08866079117284956
        size_b: 0.08203202698307563
        thickness: 0.015548567557804125
        pose: {x: -0.07659626055686469, y: -0.08466059245219903, yaw: -0.6843738722816526}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0828242927898041
        size_b: 0.06806664973227101
        thickness: 0.014161978604183657
        pose: {x: 0.1335387701008582, y: 0.07311491221138419, yaw: 0.009835784567604033}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08715508440069812
        size_b: 0.0732374505465325
        thickness: 0.011560535134377782
        pose: {x: 0.02972487333905849, y: 0.03493321086591947, yaw: 1.2484874958005596}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04304680625528623
        size_b: 0.09549478940115674
        thickness: 0.019469544186844476
        pose: {x: 0.14760956686996193, y: 0.10602118224986204, yaw: 0.863993303095171}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04078376379468618
        size_b: 0.05874665109200013
        thickness: 0.012315593518471854
        pose: {x: 0.05584731840724741, y: 0.10285319660231734, yaw: 1.4927265764478346}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.057975522690705744
        size_b: 0.05587823311684881
        thickness: 0.013334319930993314
        pose: {x: 0.001039596931192488, y: -0.08804245716921719, yaw: -2.370094863486652}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0655562721873635
        size_b: 0.07608746505938074
        thickness: 0.013566686604760488
        pose: {x: 0.13599390211111675, y: 0.04675153851542699, yaw: -1.1077239010416493}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08271713082913681
        size_b: 0.09478732404877363
        thickness: 0.014061942275007101
        pose: {x: -0.12297935799809093, y: -0.061637349388893606, yaw: 3.0469759973153074}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06190054038434985
        size_b: 0.05522455347597928
        thickness: 0.01929466229465017
        pose: {x: -0.07360188121192512, y: 0.06884198186911908, yaw: -1.8602483797875147}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.073454094340651
        size_b: 0.04405541637560556
        thickness: 0.012859137650773757
        pose: {x: 0.13675802821813807, y: -0.08393347707070098, yaw: -0.4252090658899177}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04158972277760672
        size_b: 0.05356650033682987
        thickness: 0.011768212695878962
        pose: {x: -0.1391898002355355, y: 0.035684035891605376, yaw: 1.3100896057892077}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0618659653278828
        size_b: 0.0968734517908322
        thickness: 0.013499331292054781
        pose: {x: 0.032270127018772826, y: 0.07157118747390956, yaw: -0.7840885243020166}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08275854450988385
        size_b: 0.04337399438305955
        thickness: 0.017399390424958815
        pose: {x: -0.08983690451268649, y: 0.03643084321384568, yaw: 1.5902468091463922}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08794329879281229
        size_b: 0.06334709214579434
        thickness: 0.012829452488669532
        pose: {x: 0.11729192168947469, y: -0.02456665826985832, yaw: 2.14566807520988}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08418975775185103
        size_b: 0.061289137760832516
        thickness: 0.016080999648723338
        pose: {x: -0.0031967798349844256, y: -0.02389974678234874, yaw: 0.2205448776358283}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05389439802886308
        size_b: 0.09465621551687083
        thickness: 0.018834104653822827
        pose: {x: -0.07881525050821529, y: -0.08524001434363987, yaw: 0.5486448686547187}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08004767250032477
        size_b: 0.09731405227932163
        thickness: 0.013692481252316528
        pose: {x: 0.07698182321063271, y: -0.09805349142826286, yaw: 2.3900191201171443}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04859648822339424
        size_b: 0.04931119033924965
        thickness: 0.017515056820860152
        pose: {x: -0.11963115703476077, y: -0.12006551648265962, yaw: 2.1603756816605078}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08352867936102472
        size_b: 0.0854845489552772
        thickness: 0.012132702764237667
        pose: {x: 0.10402026438683723, y: 0.08616534770925802, yaw: -2.0649594518487033}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04172656425522176
        size_b: 0.07312178911211398
        thickness: 0.01518999934637208
        pose: {x: -0.15034215641503246, y: 0.002346804730847779, yaw: -2.809082244237721}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.041484182085463714
        size_b: 0.09916441681210464
        thickness: 0.019675956677538207
        pose: {x: -0.15086703295442544, y: 0.09550193498142967, yaw: -1.9337887465873165}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09064393883710258
        size_b: 0.07961469024449208
        thickness: 0.018725844034986207
        pose: {x: 0.0810010662372819, y: -0.021376045598408458, yaw: 2.9604094485402177}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.054172342007002605
        size_b: 0.0832067669262899
        thickness: 0.01953090531987968
        pose: {x: -0.1013458962519162, y: 0.07207436810241968, yaw: 2.5755037217963768}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04597392041629566
        size_b: 0.09806041689903874
        thickness: 0.017976650099138874
        pose: {x: -0.015634812841292145, y: -0.0746615084134828, yaw: -0.5297614208982968}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06381080988878682
        size_b: 0.06426774027836218
        thickness: 0.012305710689553806
        pose: {x: -0.06874308518750429, y: 0.02667593662419393, yaw: -0.819964484729625}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05913287539074552
        size_b: 0.051003689522177875
        thickness: 0.01911492232190256
        pose: {x: -0.012514859807550044, y: 0.11127726720654418, yaw: -1.8115568908088149}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05661084939595916
        size_b: 0.04997131831059082
        thickness: 0.011989878002163144
        pose: {x: 0.132905347057423, y: -0.0826460901103667, yaw: 0.8600180428915811}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08142764502800062
        size_b: 0.06111249072880245
        thickness: 0.011894173820294476
        pose: {x: 0.09890305610098629, y: 0.058284257688669655, yaw: 2.3998403778916373}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05934967766905644
        size_b: 0.049489261389172035
        thickness: 0.014069615178523356
        pose: {x: -0.11887948093577021, y: -0.02923485020568313, yaw: 1.9322738279261005}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07350286845380449
        size_b: 0.08641658979027568
        thickness: 0.013473017452752343
        pose: {x: 0.08336750047278504, y: 0.10432245135271884, yaw: -1.7499153732361314}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06374343819717496
        size_b: 0.09708774477030649
        thickness: 0.014048540333883284
        pose: {x: -0.08998196056695394, y: 0.09380599652291849, yaw: -1.5845206325121943}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052855035755957125
        size_b: 0.07565487598929276
        thickness: 0.01975559076413948
        pose: {x: -0.15165251615525494, y: -0.07150066475641136, yaw: 2.032225232468968}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06141373102731906
        size_b: 0.06196799492734086
        thickness: 0.01403446985330915
        pose: {x: -0.009525450076854791, y: 0.0699914470931535, yaw: -0.31008126315385187}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.043214565903261296
        size_b: 0.04248218276987901
        thickness: 0.01895572448758178
        pose: {x: 0.04191950688937471, y: -0.007755209936570057, yaw: 2.7222557429274135}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.060233992841825096
        size_b: 0.0867013963917069
        thickness: 0.015049782137398882
        pose: {x: 0.09130962819122054, y: 0.04011411205109322, yaw: 1.2398875301417558}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04273046003438049
        size_b: 0.09552186764959186
        thickness: 0.010655907379721614
        pose: {x: -0.07626710683291864, y: -0.01246241926111713, yaw: -0.21472667686202218}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08167354523843914
        size_b: 0.09460597640591076
        thickness: 0.018152661387113824
        pose: {x: 0.08823702308036249, y: -0.07445530365763872, yaw: -0.4378728568365031}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.053168465990489217
        size_b: 0.09057421067791774
        thickness: 0.013895993429447327
        pose: {x: 0.005364698259366973, y: -0.09730572366109613, yaw: -0.46646106043365343}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.0850487136713747
        size_b: 0.06111185185001719
        thickness: 0.01174898745942779
        pose: {x: 0.14018536527226858, y: 0.05752659363320886, yaw: 1.300790596968974}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04591088080307083
        size_b: 0.06618368614635063
        thickness: 0.0188621721268612
        pose: {x: 0.15957319462506261, y: -0.09002493884997168, yaw: -0.4293213916011829}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05356657453745614
        size_b: 0.050740148050833364
        thickness: 0.015099882539081316
        pose: {x: -0.12852992149023973, y: -0.03116097606196433, yaw: -2.4541605129679978}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041694022856286116
        size_b: 0.08650693855217419
        thickness: 0.014730491336520338
        pose: {x: 0.06250264493872462, y: -0.06358417529054328, yaw: 0.208819997412645}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04243536971523473
        size_b: 0.05247356084851075
        thickness: 0.017293007096885877
        pose: {x: -0.04504995200759901, y: 0.04674991341139084, yaw: 1.0896984177160078}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05431498191168786
        size_b: 0.07422264455080495
        thickness: 0.011495920243833231
        pose: {x: -0.05795422742262239, y: -0.09494484845016604, yaw: -0.08532987644160794}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09374217769348539
        size_b: 0.05087325797464341
        thickness: 0.016312753065877383
        pose: {x: -0.1282478107786459, y: 0.054612724888694786, yaw: -0.8037795870701232}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0636833751775426
        size_b: 0.07727066011338868
        thickness: 0.016919490891014858
        pose: {x: 0.034649413607935525, y: 0.03420063497765763, yaw: -0.7425939931888954}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05231433090010569
        size_b: 0.08140692186157586
        thickness: 0.012208272235118344
        pose: {x: 0.012419081193295961, y: 0.0904749536800919, yaw: -0.5930051125617344}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.046267443179810956
        size_b: 0.056371444455877176
        thickness: 0.017444379235374348
        pose: {x: -0.06519341657343783, y: -0.11402225515421327, yaw: -1.0447935584977328}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06725306591866217
        size_b: 0.06851225020625942
        thickness: 0.01852537234486668
        pose: {x: 0.1266567460091564, y: 0.00999293420820041, yaw: 1.9180072659770415}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.046825366213601484
        size_b: 0.04148879976410012
        thickness: 0.01929858414855317
        pose: {x: 0.027172676320698808, y: 0.049540354776946766, yaw: 1.186306468020117}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042524489643163584
        size_b: 0.09859178110990716
        thickness: 0.01956185973465925
        pose: {x: 0.11833827444815712, y: 0.10173937727356741, yaw: -0.18112548797116368}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04571512491531407
        size_b: 0.04538942183621529
        thickness: 0.01713507916014881
        pose: {x: 0.03355428100381094, y: -0.029790665286500165, yaw: 1.4965354013488747}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.043694315135501996
        size_b: 0.08063886601097814
        thickness: 0.014476508028010088
        pose: {x: -0.140997771144729, y: 0.0022585130319197344, yaw: 2.94374875636532}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07332436914561159
        size_b: 0.0427116461224855
        thickness: 0.018027060909312283
        pose: {x: 0.15577569755880125, y: -0.06669395912344231, yaw: 1.5460112542640108}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0555376154995319
        size_b: 0.047526542915868955
        thickness: 0.015512533955040148
        pose: {x: -0.07929314932776164, y: 0.08277946876692457, yaw: -1.6240846728163016}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05566494601189305
        size_b: 0.06427312535527277
        thickness: 0.010385704698153924
        pose: {x: 0.08839127977001168, y: -0.07213949915118226, yaw: 2.2082521280887484}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04315479993625618
        size_b: 0.09582492132141805
        thickness: 0.016289115617036946
        pose: {x: -0.14375344974730075, y: -0.1096067113562792, yaw: 3.060785610651558}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.053873013072189474
        size_b: 0.06815345436494574
        thickness: 0.016505706288621566
        pose: {x: -0.13195893649270046, y: -0.05403031952183296, yaw: -2.2905345518939266}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07986676585048327
        size_b: 0.06197116493546995
        thickness: 0.018337654321655898
        pose: {x: 0.11639796296769214, y: -0.08204273313960742, yaw: -1.360850922480365}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09673066534207408
        size_b: 0.08638919291334568
        thickness: 0.011351437752094594
        pose: {x: -0.0640849533495402, y: -0.010509245944112205, yaw: -1.0768777319679597}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06227600543065073
        size_b: 0.08331480720028805
        thickness: 0.018406548356449115
        pose: {x: 0.06326146969979851, y: 0.06953619838131223, yaw: -2.9859858377253783}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08775344415530392
        size_b: 0.0757392469877466
        thickness: 0.015691238120881974
        pose: {x: 0.14658837077635659, y: 0.09905862921211459, yaw: -0.704198391376786}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06051738466658316
        size_b: 0.07060934961798095
        thickness: 0.016008005131862662
        pose: {x: -0.10650908140392465, y: 0.0843028401731242, yaw: -1.278825559544866}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048655635687566624
        size_b: 0.06626460020472302
        thickness: 0.01980100103245959
        pose: {x: -0.024904050343763834, y: 0.11259217754567324, yaw: -0.3797506298417277}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0582332327525472
        size_b: 0.07002408753744696
        thickness: 0.013252814377774766
        pose: {x: -0.0030057014947109106, y: -0.10428243541085291, yaw: 1.0883636524765352}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05657112725258098
        size_b: 0.08979352903714155
        thickness: 0.011424901298521842
        pose: {x: 0.019814134425123503, y: 0.0742456685313656, yaw: -0.05694385269054081}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04709169952931535
        size_b: 0.09548086220320273
        thickness: 0.010262217978534223
        pose: {x: 0.01061280834984396, y: 0.0033964753387843993, yaw: 2.382786805209074}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06370206158370503
        size_b: 0.09276398493536611
        thickness: 0.012546403757376607
        pose: {x: 0.08994599421727947, y: 0.0661893150584297, yaw: -2.7517812873245617}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.058371704140230594
        size_b: 0.050148774946269674
        thickness: 0.017320148301404686
        pose: {x: -0.09428273580580238, y: -0.07864341980117437, yaw: 1.346963012390633}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.061429120521540335
        size_b: 0.0943642118939706
        thickness: 0.014601076477406553
        pose: {x: -0.03855068040659845, y: 0.010423117331223364, yaw: -2.9277277520986464}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06267287057361871
        size_b: 0.059506811172125196
        thickness: 0.015858997244519786
        pose: {x: 0.07446236139004228, y: -0.07126344866412378, yaw: -1.091075610336588}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07907228863886875
        size_b: 0.05387226771830847
        thickness: 0.01776790918725094
        pose: {x: -0.14276199595740588, y: 0.02272010872228608, yaw: -1.4639874431163826}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04516629345805443
        size_b: 0.08056502919533334
        thickness: 0.014663110883080067
        pose: {x: -0.14828795415523624, y: -0.05926288943149288, yaw: 0.49425259908132935}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04678687778969758
        size_b: 0.0472712783115962
        thickness: 0.014281228661526764
        pose: {x: -0.026584512806996557, y: -0.08830189160573301, yaw: -1.6030775651376512}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06013042807167094
        size_b: 0.09787769301013541
        thickness: 0.013969334218965178
        pose: {x: 0.13948920584949195, y: 0.08171860784908375, yaw: -2.140712743541754}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08853099791448155
        size_b: 0.08906687793239963
        thickness: 0.010948834069289475
        pose: {x: -0.05570667004401955, y: 0.0712395908128925, yaw: 1.3460476073514709}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.040816801711234384
        size_b: 0.05032184683904452
        thickness: 0.015458124463423515
        pose: {x: 0.06477382918142457, y: -0.1171756963501088, yaw: 1.622149659218076}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07585042065490796
        size_b: 0.08686879137729925
        thickness: 0.016223670663045406
        pose: {x: -0.15345952468053486, y: -0.0035902002919972753, yaw: 2.5342783351307494}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.043249991997095213
        size_b: 0.0695917643663862
        thickness: 0.010816064313426455
        pose: {x: 0.0349807848794379, y: -0.06713154363910723, yaw: 2.4114249299915107}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.043460012564449424
        size_b: 0.07473256261604269
        thickness: 0.013553942778193384
        pose: {x: 0.06206990709984525, y: 0.08657509935913285, yaw: -2.7329750337083745}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07904089111576412
        size_b: 0.050828549201771114
        thickness: 0.013421792424644599
        pose: {x: -0.09721553917212246, y: -0.07136321963339252, yaw: -2.099671434794583}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.043976810767083284
        size_b: 0.08250710291980727
        thickness: 0.01708146165455985
        pose: {x: 0.041727691851480064, y: 0.04160369740402345, yaw: 2.4997961201087735}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.047601036680419116
        size_b: 0.09556217988974064
        thickness: 0.017496989754043225
        pose: {x: 0.06809897670679405, y: -0.030114932927991847, yaw: -2.5300153635762355}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.0840354758908449
        size_b: 0.07790055001214448
        thickness: 0.018982616500832678
        pose: {x: 0.12109039182642359, y: 0.034184034588140316, yaw: -2.363036011785546}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.040558977622484026
        size_b: 0.04527355289092644
        thickness: 0.01690680506163536
        pose: {x: 0.1534680245890863, y: -0.04108850030006936, yaw: 2.2002673667014863}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04629364259332008
        size_b: 0.04665139969575516
        thickness: 0.01472983213123628
        pose: {x: -0.030119098826790758, y: -0.015467589625660333, yaw: -1.6295285029735616}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.073596856267458
        size_b: 0.0631738966467836
        thickness: 0.01636260105560728
        pose: {x: -0.13939527207800748, y: 0.10392113250702503, yaw: -0.21144577431097966}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0625755017794115
        size_b: 0.04933196518305071
        thickness: 0.011175335045864241
        pose: {x: 0.07512161848954621, y: 0.11903263500998146, yaw: 0.680834990640804}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06268335211090119
        size_b: 0.05603084296607745
        thickness: 0.013501244262915312
        pose: {x: -0.04834864778600567, y: 0.0706626903939265, yaw: 3.00908478380057}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04684972992311854
        size_b: 0.08801655523192209
        thickness: 0.01573669643790097
        pose: {x: -0.10640970228734363, y: -0.05948912036402386, yaw: -1.1390970572920018}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.055518019742683555
        size_b: 0.041445544018092875
        thickness: 0.016673987473056807
        pose: {x: -0.03984714586693175, y: -0.07471482249614597, yaw: 1.2920464765556607}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05569285691542944
        size_b: 0.04807232211299182
        thickness: 0.010230720166493812
        pose: {x: -0.13933635139516976, y: -0.10078722386468346, yaw: 2.5281063311972964}
        target: false
        density: 700.0
