suite: c9
version: 1
seed: 2009
generator: "make_suites v1: challenging_scene(n_objects=9, n_targets=3, shapes=default), default TableSpec/WorkspaceConfig/SceneGenConfig, scene i seed = derive_seed(seed, i)"
scenes:
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05939855830116689
        size_b: 0.08925709867247236
        thickness: 0.013073811290254221
        pose: {x: 0.09342255015608, y: 0.06494520751012411, yaw: 1.7509902576737364}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06231890547080787
        size_b: 0.07082676749716153
        thickness: 0.012972106037117912
        pose: {x: -0.006582419628918396, y: -0.11509168819119431, yaw: -2.365395684577665}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08642365726425622
        size_b: 0.09904142616140607
        thickness: 0.015343192464842042
        pose: {x: -0.06541880124362284, y: 0.009134486325811597, yaw: -0.8488676754751059}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06491929013952025
        size_b: 0.09853809298918999
        thickness: 0.014233660876150536
        pose: {x: 0.041078676669748224, y: 0.00018994762518982817, yaw: -0.32392147445198693}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04320387186580242
        size_b: 0.08678773629088597
        thickness: 0.014645725537501326
        pose: {x: 0.09672356061459006, y: -0.05022011594426393, yaw: -0.2620349244064393}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07617041856391699
        size_b: 0.05236824098746096
        thickness: 0.01268634391977594
        pose: {x: -0.08687740426831357, y: 0.10078009944878633, yaw: -2.986552190090539}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04968441097818965
        size_b: 0.09747719953516937
        thickness: 0.014511623842528285
        pose: {x: 0.09863467070327175, y: 0.003967279381664544, yaw: 1.5824418168629002}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.058872167062958544
        size_b: 0.062311896641490144
        thickness: 0.016262110654797737
        pose: {x: 0.14362153469075806, y: -0.05478300070969571, yaw: -0.2568210655628729}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0903207926000174
        size_b: 0.08580280134625595
        thickness: 0.019809619143492715
        pose: {x: -0.13403891358439912, y: -0.08881572241029465, yaw: 0.7304143682942046}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05554199906881378
        size_b: 0.09883352185698235
        thickness: 0.01940936705470333
        pose: {x: -0.13056935571198675, y: 0.09012490457472594, yaw: 2.532728172971476}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0653107112148348
        size_b: 0.07390709733072356
        thickness: 0.01451747899428869
        pose: {x: -0.03856253872516978, y: 0.07730528908655783, yaw: -2.4926291393874855}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.048959786834723504
        size_b: 0.07507838320088257
        thickness: 0.014956870856421858
        pose: {x: 0.06613174924785467, y: 0.01908877797484712, yaw: -2.767961726179301}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04202961582510301
        size_b: 0.07875450723855049
        thickness: 0.014256385902910822
        pose: {x: 0.1211990007926007, y: -0.04975215638490503, yaw: -0.3039840148940849}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05323112498480598
        size_b: 0.07028777267678295
        thickness: 0.017709521283330795
        pose: {x: 0.019416986953927684, y: 0.046585606835390814, yaw: 2.626666318036121}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08479312268392983
        size_b: 0.09521779348658366
        thickness: 0.012226628453988309
        pose: {x: 0.06758891757681229, y: 0.09628105621538519, yaw: 1.4533651894683945}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08552808581681269
        size_b: 0.059969942975546656
        thickness: 0.012560879933100113
        pose: {x: 0.1473998973267259, y: 0.011273331644703618, yaw: -2.4507056818573734}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08754557254908646
        size_b: 0.08988133676918139
        thickness: 0.010303681014802182
        pose: {x: -0.06083947467616391, y: -0.02998103815331482, yaw: -1.0460082897569274}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04024207255508901
        size_b: 0.06220090702151304
        thickness: 0.014635202435413833
        pose: {x: -0.1283907674229128, y: 0.0360272467637803, yaw: -1.336566856694088}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09819368114702481
        size_b: 0.07903232186867042
        thickness: 0.012474295989561804
        pose: {x: 0.04595641052447713, y: 0.0394067499425825, yaw: -3.0491438807470113}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08413374293688894
        size_b: 0.06559033175509035
        thickness: 0.015519476133682906
        pose: {x: 0.12545071192616858, y: 0.020202886434987237, yaw: -1.4919976322658033}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0835573218877371
        size_b: 0.09841491333908403
        thickness: 0.0186542227399151
        pose: {x: -0.04548674841955913, y: -0.06752805927083166, yaw: 1.4458110977231522}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08911517673502414
        size_b: 0.04825267173216525
        thickness: 0.01689282209317034
        pose: {x: 0.1396536534105953, y: -0.06912298195923743, yaw: 1.3202660903070562}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.058492668333769926
        size_b: 0.06339684777213205
        thickness: 0.013687383828529874
        pose: {x: -0.06668123275152384, y: 0.023615196353123792, yaw: -2.557060598514924}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06438189876504317
        size_b: 0.08916456194679684
        thickness: 0.011783064223278215
        pose: {x: 0.06149716750781149, y: 0.09764264006854649, yaw: 1.957586354301081}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057471292106672525
        size_b: 0.05335180366039682
        thickness: 0.010719730588496273
        pose: {x: 0.07558054989999673, y: -0.07768122732345406, yaw: -2.85086158276252}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04462377812756768
        size_b: 0.040936199726775736
        thickness: 0.01757006850955005
        pose: {x: -0.12773333548221455, y: -0.10702509007501781, yaw: -1.0690010677238435}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0473957350043855
        size_b: 0.04437313883011293
        thickness: 0.01637066768197568
        pose: {x: -0.13818217351777218, y: 0.0962605563134398, yaw: -1.3572719766154873}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06133227029062288
        size_b: 0.0525646159606011
        thickness: 0.013218913370570943
        pose: {x: -0.147472584500371, y: 0.09188956775878898, yaw: -1.1564599169785508}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054876440020350546
        size_b: 0.05784827557829626
        thickness: 0.013136786004362126
        pose: {x: -0.1267525465917766, y: 0.024463214399591038, yaw: 1.2297668663943435}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04351842267017555
        size_b: 0.05173028825433043
        thickness: 0.01190378679087434
        pose: {x: -0.1521910386990973, y: -0.02493820551684385, yaw: 0.29011203310668954}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0844843522349016
        size_b: 0.05385450586466837
        thickness: 0.010155422081163159
        pose: {x: 0.03825037564917898, y: 0.051612838860471424, yaw: -2.5160729663915573}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09570637697915943
        size_b: 0.061940609957925996
        thickness: 0.019464587961532477
        pose: {x: 0.12226540744036057, y: -0.04331370795829809, yaw: 2.9283307649175807}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.052606649041581896
        size_b: 0.0985932072568445
        thickness: 0.017477531463522405
        pose: {x: 0.045694880983651875, y: -0.060619922419021324, yaw: -0.5310939998461062}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04575713320100978
        size_b: 0.04011832242894147
        thickness: 0.011542742403515471
        pose: {x: -0.03557321429767235, y: -0.018819574691306882, yaw: -1.6606242254860413}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08659116822538143
        size_b: 0.06854347980144779
        thickness: 0.01474921424927316
        pose: {x: 0.11877882214079796, y: 0.05789281229682558, yaw: 2.762389326636826}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0694611619918036
        size_b: 0.04872351618010221
        thickness: 0.011666588896736092
        pose: {x: -0.08261715394452593, y: 0.09732663358799465, yaw: 0.16561557097736257}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07380376806805182
        size_b: 0.07696067113273378
        thickness: 0.018145563112467306
        pose: {x: -0.10939765536864969, y: -0.08711661061355078, yaw: -2.1926852147175615}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04428268383466978
        size_b: 0.0866192112576783
        thickness: 0.01313182737847131
        pose: {x: 0.1435955612655531, y: -0.03033965652782151, yaw: 1.2816921266552361}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06639246171938695
        size_b: 0.06744397707095864
        thickness: 0.01760170392183954
        pose: {x: 0.10549222382105038, y: 0.04694121609605717, yaw: -1.650040010190628}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04820907478682371
        size_b: 0.06564019182994041
        thickness: 0.012349360618555344
        pose: {x: -0.08251809324092321, y: -0.022412719651880755, yaw: 0.41115194714364334}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0641689258637142
        size_b: 0.0602527245881538
        thickness: 0.011376821138228287
        pose: {x: -0.09194432375307773, y: 0.052464257358731295, yaw: 1.3377485806808718}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.043041240585647865
        size_b: 0.08057345598850132
        thickness: 0.018585719609591968
        pose: {x: -0.0036970548417921325, y: 0.10425089723940659, yaw: -1.7517881005439573}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0895167741288869
        size_b: 0.07470789086815546
        thickness: 0.013601100362152178
        pose: {x: 0.0014172810652589574, y: -0.0450237040349242, yaw: 2.7576057700442123}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07945543539195483
        size_b: 0.08635456091263272
        thickness: 0.015429665806963592
        pose: {x: -0.011834229654123757, y: 0.04151359707850211, yaw: 0.2162374985145945}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.048061669031193854
        size_b: 0.04450976097448253
        thickness: 0.010718827474951863
        pose: {x: 0.15245582428879087, y: -0.10007195073703254, yaw: -0.6917986453615841}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04059961644002199
        size_b: 0.09314481419821163
        thickness: 0.013254573356410441
        pose: {x: -0.05537282408666355, y: -0.02236657426399935, yaw: 0.766455286961151}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045096622950890196
        size_b: 0.07525634850362486
        thickness: 0.010095131269554376
        pose: {x: -0.1236204086049825, y: 0.022375551767508016, yaw: 1.0705436326447764}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04024249455670443
        size_b: 0.056736450845416606
        thickness: 0.01684913785431858
        pose: {x: -0.1320257570701482, y: -0.04601014147964523, yaw: -2.6943629185989355}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05772573179705763
        size_b: 0.0857760560866567
        thickness: 0.019821550439444068
        pose: {x: 0.07891721456363221, y: 0.016439867757212533, yaw: -0.2146512682810573}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04143036376261879
        size_b: 0.055373793822619304
        thickness: 0.015871858573024488
        pose: {x: 0.10832592739138663, y: -0.037022104873085986, yaw: 2.376702227896387}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0739543251091741
        size_b: 0.07016234176322873
        thickness: 0.018742860601201096
        pose: {x: 0.0808653417230514, y: -0.09987743863838848, yaw: -2.086458933043751}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05572615250073422
        size_b: 0.057409315437628464
        thickness: 0.014256411307213085
        pose: {x: 0.0016518115460478766, y: 0.008420306808665873, yaw: -2.837110843141363}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0502037910068049
        size_b: 0.044900896975037706
        thickness: 0.013248559515889432
        pose: {x: -0.11547262731747499, y: -0.1049551425563558, yaw: 0.2802609902402349}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0994085858726714
        size_b: 0.09343606238040228
        thickness: 0.011307871237682655
        pose: {x: -0.03878056236900998, y: 0.069004497040989, yaw: 1.2094403981859365}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07534404447451706
        size_b: 0.05858728353938235
        thickness: 0.01618532781989972
        pose: {x: 0.0456989784783442, y: 0.013745483689276555, yaw: 2.2908798531827292}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09826364225211648
        size_b: 0.04621012694293475
        thickness: 0.01659326404900799
        pose: {x: 0.12790618799082792, y: 0.019089463827266655, yaw: -0.6291231494418077}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08531382758169653
        size_b: 0.06089668758007516
        thickness: 0.011116698775698226
        pose: {x: 0.0933368477572806, y: -0.09392352832943937, yaw: -0.42773674231679193}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09851437764384322
        size_b: 0.09971092974074258
        thickness: 0.016514512932559622
        pose: {x: -0.10348595022703987, y: 0.08127718414988883, yaw: -2.502851568197866}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06583146242673757
        size_b: 0.08712560222342577
        thickness: 0.016236751023652362
        pose: {x: -0.11813439326640898, y: -0.03173992144794248, yaw: -1.0587933077693155}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0942950267780347
        size_b: 0.0680138320968425
        thickness: 0.017718818221535346
        pose: {x: -0.011063391640087588, y: 0.0009380823353872664, yaw: -1.3407851827924298}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.043932275173337365
        size_b: 0.046139949010681705
        thickness: 0.018589512317708973
        pose: {x: -0.08066280277908287, y: -0.07203146838412605, yaw: -1.2470805325313168}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046666992456236435
        size_b: 0.054094338814935305
        thickness: 0.011825814713032337
        pose: {x: 0.040488390222485245, y: 0.08315383224859625, yaw: 0.3605449576151418}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04999150620968508
        size_b: 0.05007586861936372
        thickness: 0.014643896007967805
        pose: {x: -0.007463623032106043, y: -0.10409372574616482, yaw: 2.0363138081576926}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.059040754331822806
        size_b: 0.05756167361435899
        thickness: 0.010429719578641666
        pose: {x: 0.02326812802982994, y: 0.10272601074927247, yaw: 2.9349582866346484}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07798699146893191
        size_b: 0.04161794488702087
        thickness: 0.014917360213918922
        pose: {x: -0.11066220510617657, y: 0.01728741515345441, yaw: -2.907023743505193}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06804195570982054
        size_b: 0.08343154785693571
        thickness: 0.013837137114547619
        pose: {x: 0.08405002064651393, y: 0.022129035776003725, yaw: 0.17554414512087968}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.045965923734656716
        size_b: 0.04901303897506444
        thickness: 0.014162670708148266
        pose: {x: 0.09842277278703213, y: 0.1012186877570759, yaw: 0.5153608624679493}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04113480343644521
        size_b: 0.05579102086118222
        thickness: 0.014407071082262836
        pose: {x: -0.024235394530064167, y: 0.10307481647144189, yaw: 1.673039955278809}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.062998487634381
        size_b: 0.07964792970317511
        thickness: 0.017012261299801105
        pose: {x: 0.06743858953249224, y: -0.08473155900859074, yaw: -1.4529208624624859}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.052277664032010056
        size_b: 0.0668075723720622
        thickness: 0.015429018413604102
        pose: {x: -0.12122880732427088, y: -0.03808282098866331, yaw: 0.74262226732559}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07418962617344994
        size_b: 0.07175622049380051
        thickness: 0.01927346744516158
        pose: {x: -0.024776042834673384, y: -0.07927547025757259, yaw: 0.657302306112217}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07303123712626003
        size_b: 0.04783656032489103
        thickness: 0.012317496625366747
        pose: {x: 0.014185728889382021, y: 0.019642382613441728, yaw: -0.3189997086794709}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06739710574687101
        size_b: 0.07145909208464124
        thickness: 0.013624247472376344
        pose: {x: 0.134929459263635, y: -0.0742418182523196, yaw: 1.6170783308094734}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.042124431270742516
        size_b: 0.07279138734981588
        thickness: 0.010530544761139201
        pose: {x: -0.01587159844007527, y: -0.06596263250957071, yaw: 0.8681194253382856}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05198069212803132
        size_b: 0.060946378848832666
        thickness: 0.01203737056174985
        pose: {x: 0.07591067348009431, y: -0.039481249701025734, yaw: 2.3838301997398066}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08084224573585086
        size_b: 0.07147804549731325
        thickness: 0.018984088592908527
        pose: {x: -0.10341089475764434, y: 0.09364378630260543, yaw: 2.0383778557967336}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06246972252992182
        size_b: 0.0756479088596636
        thickness: 0.010752063209184409
        pose: {x: -0.12461119113447343, y: -0.0992274402781681, yaw: 0.13917293273091813}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05149328692540363
        size_b: 0.052783264250611604
        thickness: 0.013691472799861713
        pose: {x: 0.04921698019727763, y: 0.018612710726692374, yaw: -0.04341631321221051}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06115111965023111
        size_b: 0.04298550299038334
        thickness: 0.014368656153924755
        pose: {x: -0.008510772398630673, y: 0.10233974326922861, yaw: 2.394959129599183}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05876404306558107
        size_b: 0.06914256405987021
        thickness: 0.015235336541919553
        pose: {x: 0.07403887147097707, y: 0.09841102142258001, yaw: -1.956266673099105}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09827468081911173
        size_b: 0.0525625542486121
        thickness: 0.012820259654921905
        pose: {x: -0.0853897291535012, y: -0.001956833864974944, yaw: -1.7676734087078336}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04404003497828917
        size_b: 0.0812941060031569
        thickness: 0.014050707041314846
        pose: {x: 0.04028845603870107, y: 0.0027231226143256404, yaw: 2.1938351741542332}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.058639695633737
        size_b: 0.07649871219664534
        thickness: 0.018375240457065217
        pose: {x: 0.025623972295060533, y: 0.10196512042361988, yaw: 2.8197250864641132}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05864836732855843
        size_b: 0.05319529199072175
        thickness: 0.01694267625628261
        pose: {x: -0.050685549808161035, y: -0.05098827112826765, yaw: 2.302079866347259}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07839350232460582
        size_b: 0.04333750337376116
        thickness: 0.01836994189509035
        pose: {x: 0.1532532632485832, y: -0.06385027636373447, yaw: 1.7501969953306116}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05986950423098651
        size_b: 0.08842407317246044
        thickness: 0.019541082136609433
        pose: {x: 0.08946535589353069, y: -0.07144681749279981, yaw: 0.7399520543989788}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06802588400402795
        size_b: 0.06453586667131639
        thickness: 0.015047873078258556
        pose: {x: 0.02980082357672295, y: -0.057658986045522616, yaw: -0.6680632811894931}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06374657610465531
        size_b: 0.06327593465076714
        thickness: 0.012894871448636805
        pose: {x: -0.08420414010094138, y: 0.007319153157701069, yaw: 0.5165099124309758}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0867548617539449
        size_b: 0.04748626395741506
        thickness: 0.018551128157090792
        pose: {x: -0.047612534906778956, y: 0.09420969765458426, yaw: 2.5044107571442167}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06947696863165434
        size_b: 0.09432050023881938
        thickness: 0.011166070972333533
        pose: {x: 0.10772033024863682, y: 0.008415951334193697, yaw: -1.5796253361595143}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.059336019807768425
        size_b: 0.08908145678642426
        thickness: 0.019901526847694726
        pose: {x: 0.05089316003433883, y: -0.11801470456113541, yaw: -2.109397173856511}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05981555081187433
        size_b: 0.07253802284332359
        thickness: 0.014299355400905432
        pose: {x: 0.011439083811981665, y: -0.04877935579207958, yaw: -2.198787002277469}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06878517550751857
        size_b: 0.07896408961069364
        thickness: 0.01983776181622593
        pose: {x: -0.09090659522567358, y: 0.10889902228665414, yaw: -2.927052515721291}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.048216283035765965
        size_b: 0.08208148615902698
        thickness: 0.014822365420230629
        pose: {x: 0.0345628781904272, y: 0.010598193538028306, yaw: 1.9102804234857604}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.050494722042175436
        size_b: 0.05222666015976925
        thickness: 0.014224153483862656
        pose: {x: 0.09154659939617629, y: 0.09129462891021684, yaw: 2.9179925398989353}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08772200123769973
        size_b: 0.07433501831555439
        thickness: 0.018727177103773692
        pose: {x: -0.07461612392136284, y: 0.01704290698075256, yaw: 0.5875601380992106}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06518796626485088
        size_b: 0.08586893753974952
        thickness: 0.01033796825661764
        pose: {x: -0.00729776988908809, y: 0.05861624178731634, yaw: 1.1478603377127552}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04952817711052854
        size_b: 0.056046227385693426
        thickness: 0.012974648141959425
        pose: {x: 0.14872912366368252, y: -0.05206952673893682, yaw: 1.5701475006401315}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.048382270918111356
        size_b: 0.07388060875334154
        thickness: 0.014286247919832708
        pose: {x: -0.005779588528674211, y: 0.1126807146313394, yaw: 2.5166661700215007}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07989453711972928
        size_b: 0.040520508076187296
        thickness: 0.01897814240565599
        pose: {x: 0.0010050923909443758, y: 0.10500491882578816, yaw: 2.6961066761445727}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08483151771284922
        size_b: 0.047783704195427275
        thickness: 0.012779145115025797
        pose: {x: -0.000270727065840054, y: 0.018957908617553754, yaw: -0.7650538000299769}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07040168164264578
        size_b: 0.04214000938511996
        thickness: 0.01861572558563163
        pose: {x: 0.11219455665794445, y: 0.0668969462064472, yaw: -0.2197834293337153}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04739111834657992
        size_b: 0.0422735373410302
        thickness: 0.010200486516726929
        pose: {x: 0.09329404415226825, y: -0.11695586450572537, yaw: -2.434445026906764}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0703105338825152
        size_b: 0.07290907879538269
        thickness: 0.013324884504769192
        pose: {x: 0.09250119540379312, y: -0.03137956568812649, yaw: 0.2722182335510186}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08066399915860017
        size_b: 0.0451327699657292
        thickness: 0.014178192729669949
        pose: {x: -0.13140642404327826, y: -0.05036638560152816, yaw: 2.5527005671685865}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05979461019317091
        size_b: 0.04558222896662139
        thickness: 0.010349491852386648
        pose: {x: -0.037956263703015414, y: -0.04935276509553446, yaw: -1.4433520494677414}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0966213270544542
        size_b: 0.06843223722867885
        thickness: 0.01905396618287626
        pose: {x: -0.12082430384738374, y: 0.0592370452876947, yaw: 0.7334506535243595}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04204324055063828
        size_b: 0.06339461800490384
        thickness: 0.017953223636128442
        pose: {x: 0.0789117530211004, y: 0.11726018797930027, yaw: -1.8798352412517743}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07101312958097655
        size_b: 0.08730874735815396
        thickness: 0.016459999652297237
        pose: {x: -0.12140306907835913, y: 0.015989588359796893, yaw: 2.38390124190689}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06409307838452447
        size_b: 0.05353419151297143
        thickness: 0.013781607981541162
        pose: {x: -0.03244061571251067, y: 0.00718721437962172, yaw: -2.3212911119830686}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04231218294663837
        size_b: 0.09862219823536894
        thickness: 0.013005737994075244
        pose: {x: 0.14640942188709857, y: 0.0056587789125895505, yaw: -0.4081749186769077}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04824078141707351
        size_b: 0.06977965501431503
        thickness: 0.019042657267755655
        pose: {x: 0.0783145913981348, y: 0.09733957071845104, yaw: -2.77497938973146}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05069843231304727
        size_b: 0.08771164601037569
        thickness: 0.015816760560689282
        pose: {x: 0.025970628343874536, y: -0.1102178233236938, yaw: 0.8553743654953858}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.044189511001581916
        size_b: 0.09932793344923102
        thickness: 0.013740886023248269
        pose: {x: 0.023687996888767868, y: 0.0742773618113402, yaw: -0.11874084951923258}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05826273764113417
        size_b: 0.07862473875229034
        thickness: 0.013263352209881117
        pose: {x: 0.07978587140878354, y: 0.00043552051532527725, yaw: 2.8600350197085005}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.056253705269642365
        size_b: 0.09259764081756455
        thickness: 0.015895608250032712
        pose: {x: 0.10713788926432796, y: -0.10534853806311853, yaw: -2.349775728963391}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07209577122911884
        size_b: 0.07299911211031045
        thickness: 0.015576227259357695
        pose: {x: -0.1192464254878827, y: -0.07653563183263971, yaw: 0.980865416507732}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06927787600103971
        size_b: 0.06292305561603673
        thickness: 0.017238641080924925
        pose: {x: 0.13476286402455287, y: 0.07821240485685418, yaw: 2.5196073823346303}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06668791140380309
        size_b: 0.08196770099890019
        thickness: 0.018148165514240956
        pose: {x: 0.11196355530831252, y: -0.013448742688310438, yaw: -0.35622170017830523}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05901286126832131
        size_b: 0.08988508842318124
        thickness: 0.012298666584099642
        pose: {x: 0.012182725555749493, y: 0.06883042962048086, yaw: -0.28281253989401955}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07549008236839919
        size_b: 0.05862764738434266
        thickness: 0.01320176893547367
        pose: {x: 0.03547394060153061, y: 0.11407069412278542, yaw: -2.9929922131996847}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07100398204721733
        size_b: 0.05305807619769595
        thickness: 0.019690484131088773
        pose: {x: -0.12700065117366294, y: 0.0007868609066671306, yaw: 1.0980954995749332}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08998801223494068
        size_b: 0.04361820813511744
        thickness: 0.013090966213466407
        pose: {x: 0.009187571464312816, y: -0.008584548583803059, yaw: -0.5817833547455793}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09840017801972492
        size_b: 0.061427404709135464
        thickness: 0.01707838992752876
        pose: {x: 0.03818490945185191, y: -0.0808651288393582, yaw: 0.4200700283070211}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04810551604398174
        size_b: 0.041480404134674166
        thickness: 0.016588577827942236
        pose: {x: -0.14528120047717102, y: 0.07077025157221997, yaw: -1.952425059309829}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06830762135363495
        size_b: 0.04463427598111818
        thickness: 0.017419266422123006
        pose: {x: -0.1298995002933898, y: -0.09236791028092955, yaw: 1.6209219431781499}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.07491013492577928
        size_b: 0.08879499930606902
        thickness: 0.013443582486067475
        pose: {x: 0.03492199831902193, y: -0.0500586029481441, yaw: -1.3740737079840188}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.09415228697833473
        size_b: 0.04021589224725669
        thickness: 0.010538368394933037
        pose: {x: -0.09376015683830245, y: -0.10529524516602612, yaw: -3.011821413414487}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06639810851745956
        size_b: 0.04417862464210902
        thickness: 0.01791290218815779
        pose: {x: 0.08914295980514901, y: 0.048893048504284706, yaw: -2.364812182507517}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04475088108458526
        size_b: 0.05753355509381672
        thickness: 0.01481112780238075
        pose: {x: 0.029482802055127405, y: 0.016980418421426474, yaw: 0.41319634456143284}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07985172737443368
        size_b: 0.09675520827313139
        thickness: 0.013367409396415912
        pose: {x: 0.028789023214195797, y: 0.09878800015783354, yaw: 1.0126765186539108}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07397556211988796
        size_b: 0.07207158430742719
        thickness: 0.012429262709343874
        pose: {x: -0.12796606234675514, y: 0.035039979332725374, yaw: 0.2612894831482331}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04689634381107563
        size_b: 0.08240563217148111
        thickness: 0.011803409959933122
        pose: {x: -0.1318512347181801, y: 0.10829845888347532, yaw: -2.4829331206064116}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05889674314676532
        size_b: 0.0828023268443145
        thickness: 0.019080283467475107
        pose: {x: 0.1268442773978838, y: -0.057393145022352356, yaw: -2.9079792346161124}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04081378759775132
        size_b: 0.07058916993863032
        thickness: 0.01774877283532449
        pose: {x: -0.06587424959877024, y: 0.0053114922436882095, yaw: -2.2148744860433665}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05204649940853237
        size_b: 0.08557392161745238
        thickness: 0.01640359896707051
        pose: {x: -0.11214872283374033, y: 0.0212920327506968, yaw: -2.1519292311077947}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04489628170915269
        size_b: 0.04507963320486451
        thickness: 0.014235977509567708
        pose: {x: 0.14817796471382538, y: -0.09062237862206682, yaw: -0.20472097386804}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09856560477747106
        size_b: 0.05285254695689709
        thickness: 0.011044251267520946
        pose: {x: -0.084165212297415, y: -0.03926255514120727, yaw: 1.1668950388794324}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07704680211080533
        size_b: 0.07753505564826704
        thickness: 0.013210723990689175
        pose: {x: -0.033589128925545275, y: 0.05431767414213681, yaw: -2.9159117676962762}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0658336837129666
        size_b: 0.07108025370113438
        thickness: 0.013762686600013882
        pose: {x: 0.05860941304100391, y: 0.08621787783047694, yaw: 2.6160103767241942}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08865013676656165
        size_b: 0.05556999167975065
        thickness: 0.01487818512903858
        pose: {x: 0.13009467044234393, y: -0.015231115439288675, yaw: -0.924349587163511}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07771313934526239
        size_b: 0.08491246659242564
        thickness: 0.012425277235527585
        pose: {x: 0.04163893638297975, y: -0.010099009010530985, yaw: 2.0256437826533498}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08117630041500737
        size_b: 0.057812637637682615
        thickness: 0.012277229201846662
        pose: {x: 0.07848525974231604, y: -0.10533916457385445, yaw: -2.2595682998618387}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04938274103543393
        size_b: 0.063501500438819
        thickness: 0.01971719124866486
        pose: {x: -0.10352752598382911, y: 0.10237933612541822, yaw: -1.2301453802519025}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09843886530541449
        size_b: 0.0904659751483024
        thickness: 0.018749577288334783
        pose: {x: 0.13420012189384162, y: 0.0251372327974008, yaw: 1.7697164813753368}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.052865628391698
        size_b: 0.06603991692820545
        thickness: 0.01809080240179433
        pose: {x: 0.04756878622645461, y: 0.09405249857511033, yaw: 2.5497052580185695}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04054578442856207
        size_b: 0.06088211028063607
        thickness: 0.013654771642788551
        pose: {x: 0.04424022682750847, y: 0.02007840760915533, yaw: 2.283619563669566}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06692430968927109
        size_b: 0.04792126448522615
        thickness: 0.01326786101206257
        pose: {x: -0.10424629776561546, y: -0.03898036213818522, yaw: 1.1158550171695882}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05834275138328256
        size_b: 0.05241913282085653
        thickness: 0.018725175208215594
        pose: {x: -0.1000752250628088, y: 0.018202406549362223, yaw: -0.6109287786034971}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08478471961616682
        size_b: 0.0714586437335331
        thickness: 0.016924376836033588
        pose: {x: 0.05887961322272784, y: -0.0772223797738388, yaw: 2.194359294078385}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07294180097253783
        size_b: 0.04944166158944398
        thickness: 0.011596053567701929
        pose: {x: 0.14087561783342092, y: -0.07087722979796815, yaw: -3.0991065835891307}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09361612878394325
        size_b: 0.07058337476883073
        thickness: 0.01039146127782866
        pose: {x: -0.03922423048164263, y: 0.049774239513469466, yaw: 1.5585211766955487}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07310779573481391
        size_b: 0.06919520685478861
        thickness: 0.011749115518452122
        pose: {x: -0.03644071465705098, y: -0.08938733804328036, yaw: 2.285534652072375}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06647584048898478
        size_b: 0.07354341192641159
        thickness: 0.016740909187745737
        pose: {x: 0.05824922427360721, y: 0.017144470041638105, yaw: -1.5982807747683097}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05967556363543649
        size_b: 0.08937903769350747
        thickness: 0.015322794673302944
        pose: {x: -0.1089016866946207, y: -0.011349116249896013, yaw: -1.069150070940156}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07913179163143422
        size_b: 0.04427905868880106
        thickness: 0.015579065915609421
        pose: {x: -0.03291733678621167, y: 0.006447909977070926, yaw: -0.47163266155992245}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045206130242940644
        size_b: 0.08230023815632467
        thickness: 0.015731976008976155
        pose: {x: 0.08034675243975499, y: 0.08164452488882666, yaw: -2.805327281736054}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07681491749501317
        size_b: 0.09589478556052965
        thickness: 0.015214298543691187
        pose: {x: -0.0133033231936149, y: 0.08476629046131445, yaw: 2.419398722964254}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044723491599060076
        size_b: 0.06629673235189176
        thickness: 0.01578660434539913
        pose: {x: -0.1610370652798856, y: 0.060294586571003894, yaw: 2.7033058114333732}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0605062578454594
        size_b: 0.08582082808432845
        thickness: 0.010513920826091419
        pose: {x: -0.10005598526572969, y: 0.08315495355166726, yaw: 0.05804194452380029}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09482624603955483
        size_b: 0.058897327879731065
        thickness: 0.019411423648623707
        pose: {x: -0.024458350056557554, y: -0.08715642668847036, yaw: 2.1563975098384924}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08479384235349052
        size_b: 0.09117372789901443
        thickness: 0.017670014124754566
        pose: {x: 0.11483137742821853, y: -0.01955722734201615, yaw: -0.16609040605425962}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09277839474438239
        size_b: 0.061888011229328674
        thickness: 0.017993654738786793
        pose: {x: 0.027008741019593573, y: -0.0066005828011193556, yaw: -0.03644487275295827}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0775308242285421
        size_b: 0.09837927320425205
        thickness: 0.015721865354346953
        pose: {x: 0.054535404860735104, y: -0.07312989794006286, yaw: -3.057853420065013}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.041933333139451495
        size_b: 0.09024674143937837
        thickness: 0.013035119864275739
        pose: {x: -0.00024838934022042986, y: 0.045085652048277185, yaw: -0.07821358621035568}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04172254648107349
        size_b: 0.055418473094705614
        thickness: 0.012976822570141695
        pose: {x: -0.06121134559929427, y: 0.10875404673966638, yaw: -1.0443615556333126}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05097118551487711
        size_b: 0.045017310698122724
        thickness: 0.010160621005048416
        pose: {x: 0.10987824076315719, y: -0.07283756905831464, yaw: -1.525375133039709}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07355242104565975
        size_b: 0.08509584694379399
        thickness: 0.01366928809054907
        pose: {x: -0.14091721465782928, y: 0.07422024207711295, yaw: -1.0858014730330185}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04490148484588757
        size_b: 0.0728760287135288
        thickness: 0.013079617599925276
        pose: {x: 0.0716098243149432, y: 0.08299498971533484, yaw: -0.9717844992044498}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.042321392201686646
        size_b: 0.06699830428082904
        thickness: 0.013993315507400548
        pose: {x: -0.05815894089002473, y: 0.04841965697220005, yaw: 1.1963158459230652}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09898724352678602
        size_b: 0.07288779189714298
        thickness: 0.01345530775444893
        pose: {x: -0.0618146382235461, y: -0.05713119064988249, yaw: -0.5762005879159315}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05136613247325747
        size_b: 0.056910354387867616
        thickness: 0.012645391696567396
        pose: {x: 0.11426911191831457, y: 0.021359752517155856, yaw: -1.5187691157625476}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08873527857852573
        size_b: 0.0663192028986654
        thickness: 0.01914313481872167
        pose: {x: 0.0397330327350551, y: 0.014544006635834578, yaw: -3.020561920876469}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042006674362383395
        size_b: 0.07827141715756607
        thickness: 0.011351780752174093
        pose: {x: 0.13451672943144746, y: -0.03111282614930573, yaw: 1.032027092924662}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04523902607790075
        size_b: 0.08722565686608807
        thickness: 0.013297541739704388
        pose: {x: 0.04375940006829904, y: -0.06161115979940923, yaw: -1.8463766748185986}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05654445056485538
        size_b: 0.08942872815846636
        thickness: 0.019281137194627092
        pose: {x: 0.09149562612265763, y: -0.08884160140725536, yaw: -0.14782795885565791}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.059289621256259493
        size_b: 0.05585368447779693
        thickness: 0.011806837961366874
        pose: {x: -0.06769075008646551, y: -0.05454745726833608, yaw: -1.8920795215023816}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04633458010228022
        size_b: 0.05413514453925099
        thickness: 0.012685913089825784
        pose: {x: 0.15224888658703378, y: -0.09006121403417887, yaw: 1.7843827976385152}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06780646205824384
        size_b: 0.060731742981100706
        thickness: 0.017348694801024342
        pose: {x: -0.07253167650502525, y: 0.038474079933440694, yaw: 1.5458301724279604}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08107140710272887
        size_b: 0.05736008048844336
        thickness: 0.01657829440276478
        pose: {x: 0.014782135012141488, y: 0.09793610942043206, yaw: -2.1416378268470897}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.05016439973084037
        size_b: 0.09087777438165183
        thickness: 0.014154250616781217
        pose: {x: 0.07489311847256377, y: 0.012899295784881526, yaw: -2.491983678609387}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0402457046983854
        size_b: 0.07701164502067079
        thickness: 0.016590112225161133
        pose: {x: 0.14382439041748987, y: -0.037057434202952905, yaw: 0.9413253487269264}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05799109154290384
        size_b: 0.07283178672113119
        thickness: 0.01719109278974158
        pose: {x: -0.0793197598346579, y: 0.05031394701876602, yaw: -1.5415912621666314}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.058228706825698896
        size_b: 0.07343786062357863
        thickness: 0.012805129306176038
        pose: {x: 0.10118968630441441, y: -0.10464329185516966, yaw: -1.7531480170488585}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046835713899389605
        size_b: 0.05499528442261847
        thickness: 0.015377134536336323
        pose: {x: 0.08019458427136593, y: 0.10640511759255424, yaw: 2.9564774974155252}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09745942480565528
        size_b: 0.04130548712362732
        thickness: 0.016105611601542162
        pose: {x: 0.006790997794599546, y: -0.05074152163953029, yaw: 0.6659357768658709}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.040568824937141035
        size_b: 0.0892503244108008
        thickness: 0.015311487284929343
        pose: {x: 0.14678550744242896, y: 0.006301474880713541, yaw: -2.7894470045542894}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09941415362123315
        size_b: 0.09285706959825155
        thickness: 0.01561548876356168
        pose: {x: -0.0010730562460476642, y: 0.07300041743733895, yaw: 2.43830063796522}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07930239573509956
        size_b: 0.09213753221856925
        thickness: 0.016626354384446214
        pose: {x: -0.08793769180917144, y: -0.024522269127501217, yaw: 3.009915391794059}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.056398603377772916
        size_b: 0.08370416068359324
        thickness: 0.01364058515863581
        pose: {x: -0.040294785613590206, y: 0.007247862375631936, yaw: 1.786606777233386}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08874045114161744
        size_b: 0.09431354061852165
        thickness: 0.011075400711680538
        pose: {x: -0.15112975417946767, y: -0.031338451256777464, yaw: 2.344579746621446}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07572906274734609
        size_b: 0.06113027786298339
        thickness: 0.010061101493057164
        pose: {x: -0.0757593128800691, y: 0.10166484746497292, yaw: -2.5252446711592667}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0776283159870191
        size_b: 0.04220279379677534
        thickness: 0.017797775499023945
        pose: {x: -0.08016859426530859, y: 0.04996656840692909, yaw: 0.9443639526212504}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04013206234185847
        size_b: 0.07491846973096777
        thickness: 0.01247059765108491
        pose: {x: -0.15217521594285358, y: 0.06218655373428558, yaw: 2.8748447210527477}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04169670860740439
        size_b: 0.08482770756011865
        thickness: 0.010962471432175398
        pose: {x: 0.1265459635327127, y: -0.0020199571893164976, yaw: 0.8485034346626192}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07079635666959577
        size_b: 0.06709284849825378
        thickness: 0.015926071744936737
        pose: {x: 0.03699010755268578, y: 0.0951488894642168, yaw: -1.88066917292379}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09392943602624558
        size_b: 0.04084064095630818
        thickness: 0.019787655686592354
        pose: {x: 0.05585230065730201, y: 0.012643155921032406, yaw: -2.8250408361716044}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04365331014415396
        size_b: 0.07438077670682894
        thickness: 0.018780095216985378
        pose: {x: -0.14715352948320745, y: 0.11806571082856386, yaw: -1.8827516507264699}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06280790887395221
        size_b: 0.07352139015430739
        thickness: 0.01862646646965343
        pose: {x: -0.03466035925804386, y: 0.11340276296826879, yaw: -1.1350721967511403}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05916232921710415
        size_b: 0.06099305136312978
        thickness: 0.014182413410440955
        pose: {x: -0.02335318804803957, y: -0.10179212789672373, yaw: 0.030264699275080797}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.059267995533701864
        size_b: 0.0578490900915968
        thickness: 0.013940061579603816
        pose: {x: 0.13654683457122452, y: -0.044286960269095066, yaw: 1.235760325041534}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09035397620090946
        size_b: 0.08385080956758513
        thickness: 0.016820844255026043
        pose: {x: 0.10343287838563012, y: 0.03938316610356115, yaw: -1.3502722644583487}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09696024867259001
        size_b: 0.08170848937934438
        thickness: 0.01716766549448892
        pose: {x: -0.05148381225577123, y: 0.031549175713111, yaw: -1.9687908792572373}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06357938605651525
        size_b: 0.08658477269309006
        thickness: 0.012071776041300511
        pose: {x: -0.12603941238039554, y: 0.06927910420493893, yaw: 2.3614893059059687}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052816515191234537
        size_b: 0.07965154895340221
        thickness: 0.018127349669283893
        pose: {x: 0.007141736340825766, y: -0.04297341234092768, yaw: 2.3025716832802887}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07460474118402034
        size_b: 0.04786410587057987
        thickness: 0.013801488164808102
        pose: {x: 0.020474523208384596, y: 0.09975907096140765, yaw: 0.4484235698439947}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.043294223139562715
        size_b: 0.08247182405960651
        thickness: 0.01510328490153004
        pose: {x: 0.06287035669622901, y: -0.04783868730067939, yaw: 0.0329033308596971}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0655063961433392
        size_b: 0.046858518888975804
        thickness: 0.011060904038168671
        pose: {x: -0.1086313290481199, y: 0.08794757093565711, yaw: -1.9563106280031533}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08959389827035465
        size_b: 0.0631916520311034
        thickness: 0.014347578630437324
        pose: {x: 0.021919607520596268, y: -0.09476478870661754, yaw: -1.4940187413611559}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04355203895489111
        size_b: 0.09084894265237328
        thickness: 0.01842795957354403
        pose: {x: 0.02094243694260875, y: 0.012104390907555662, yaw: 1.4944879299914096}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06593992806910304
        size_b: 0.08232232659288541
        thickness: 0.017011359895833064
        pose: {x: 0.12290050902147749, y: -0.006527748350146419, yaw: 1.5021734960887603}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045501192387586
        size_b: 0.060725162347208796
        thickness: 0.010975211417026993
        pose: {x: 0.07786181542871631, y: 0.033798651980918554, yaw: -2.244632143948041}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0991152540853566
        size_b: 0.05786310517394327
        thickness: 0.013066022673697006
        pose: {x: -0.1020922238345854, y: -0.02389349750268556, yaw: 2.332627387282165}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05999567694286084
        size_b: 0.09015858014164371
        thickness: 0.01789108099392563
        pose: {x: -0.03653269393396815, y: 0.06886088196767554, yaw: 0.023449907746559973}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.055431119222068774
        size_b: 0.05849374327193232
        thickness: 0.013202370054708586
        pose: {x: -0.023361545361544056, y: -0.008850108940317764, yaw: -2.467647221252845}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05683619033766055
        size_b: 0.08498590603565384
        thickness: 0.011397284452049468
        pose: {x: 0.08286211296761253, y: 0.10050364622474561, yaw: -1.1409392839130144}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05146841550104522
        size_b: 0.07717415978417311
        thickness: 0.019182520222259684
        pose: {x: 0.012555787378737054, y: -0.014455694375931472, yaw: 1.0865544520656751}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0417621146184642
        size_b: 0.05267386722986845
        thickness: 0.01210075520572753
        pose: {x: 0.08841282753259525, y: -0.09011442535441322, yaw: 1.3165468900638038}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09091801894250671
        size_b: 0.06056321452332092
        thickness: 0.019019475210009417
        pose: {x: 0.09511346271495016, y: 0.0802367918470803, yaw: -1.7777008135601198}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06512965054680839
        size_b: 0.06279530921062049
        thickness: 0.019689248035153144
        pose: {x: -0.14373015254088087, y: -0.0285763229468375, yaw: 2.531704949465518}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04506671821830299
        size_b: 0.05012172605347235
        thickness: 0.011646364101757567
        pose: {x: 0.10881726958323445, y: -0.020505015133427628, yaw: 1.541459600309774}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04596559671759413
        size_b: 0.057398411614863386
        thickness: 0.010451205824328224
        pose: {x: 0.15418768944199251, y: -0.09661314156178441, yaw: 1.7701313311929594}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09889703774663239
        size_b: 0.07681129705758839
        thickness: 0.012692028298178728
        pose: {x: -0.14361598192075561, y: 0.06804644235345664, yaw: 2.1846042683831497}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052958387199545924
        size_b: 0.0888250655816826
        thickness: 0.011498498193688374
        pose: {x: -0.09723817290253407, y: -0.09035952312132675, yaw: -2.381830613006654}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08945732148184571
        size_b: 0.048376632539418166
        thickness: 0.012295170098261601
        pose: {x: 0.016763938079035177, y: 0.06867729880449558, yaw: -1.2363515090381654}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.08498653719925259
        size_b: 0.0731015454524932
        thickness: 0.018476480523685033
        pose: {x: -0.06871360676517654, y: -0.09126511173735896, yaw: -0.32758027831045045}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.040145022141875625
        size_b: 0.07475840130731684
        thickness: 0.011398698520143606
        pose: {x: -0.08264241781878373, y: 0.0276195936989416, yaw: 1.5543645885309099}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08301649390187046
        size_b: 0.09407233153895643
        thickness: 0.01871797712627872
        pose: {x: 0.05687931029598971, y: 0.06940938988519413, yaw: -0.1196223808545609}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05703386493042224
        size_b: 0.04208339953667217
        thickness: 0.015503366809003227
        pose: {x: -0.14266946701846375, y: 0.01232665528035129, yaw: -2.8433162920021133}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04064072281515158
        size_b: 0.07638799276531455
        thickness: 0.019076589860340477
        pose: {x: -0.019976222982814734, y: 0.04612961672273477, yaw: 3.127793418621719}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04257612479047906
        size_b: 0.05142639346847092
        thickness: 0.014879833234243196
        pose: {x: -0.011867654209148327, y: 0.11410001050862156, yaw: 1.134621405290483}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09854903115908567
        size_b: 0.08999171212312801
        thickness: 0.018819450650071068
        pose: {x: 0.045981951931075016, y: -0.049952011545611616, yaw: 2.07801802244519}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08066401788340825
        size_b: 0.07257402909526528
        thickness: 0.016214735699515398
        pose: {x: 0.13628850725225594, y: -0.014219769259650811, yaw: 1.7981574973105774}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04849560234527701
        size_b: 0.07490282221755357
        thickness: 0.015565639771618716
        pose: {x: 0.14491616509819016, y: -0.08233033475053086, yaw: -0.16766009426565454}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06620521162114525
        size_b: 0.04409044931938469
        thickness: 0.016467159126284138
        pose: {x: -0.09503448626616935, y: 0.09297553288134075, yaw: 1.9128674290009329}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04011151907488247
        size_b: 0.056452106413457555
        thickness: 0.013104763270331145
        pose: {x: 0.09113952196469036, y: 0.011241625128655036, yaw: 2.781671719608245}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09556780776447163
        size_b: 0.05248772245139015
        thickness: 0.015576634133099919
        pose: {x: 0.0966740647261516, y: 0.08520368564972655, yaw: 0.6180231944097709}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046054435144043074
        size_b: 0.06448569073567673
        thickness: 0.014824576294433709
        pose: {x: 0.14241827574187552, y: -0.005475752327375438, yaw: 0.4839485482082577}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.040459681506287336
        size_b: 0.08849215873184257
        thickness: 0.014302876664922252
        pose: {x: -0.05522870543216754, y: -0.04435349773344513, yaw: 0.08368240352849066}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05647502503354077
        size_b: 0.08777770404473118
        thickness: 0.01727142865738955
        pose: {x: 0.011168289606532406, y: -0.08473545843480061, yaw: -2.0632113767335047}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08632787917455204
        size_b: 0.05807077113586595
        thickness: 0.010719864513478899
        pose: {x: -0.10333210212444377, y: -0.08483268892594042, yaw: 2.426059009549199}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06462803439270431
        size_b: 0.09749401115843806
        thickness: 0.01921458695321053
        pose: {x: 0.13123839540120236, y: -0.09599008762555002, yaw: 1.8789903955324663}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.048591346662888404
        size_b: 0.04559665131354432
        thickness: 0.013660185721471419
        pose: {x: 0.003823598343192517, y: -0.020129176453356483, yaw: 0.24969016166104918}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09653862656320014
        size_b: 0.04884120730456198
        thickness: 0.011424351725370882
        pose: {x: -0.0012206631458883122, y: -0.08573677061540354, yaw: 1.6891862146949368}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08472684648072532
        size_b: 0.06551896767958716
        thickness: 0.017312788045511732
        pose: {x: -0.013274939471809171, y: 0.013568015928881336, yaw: 3.0051156903075222}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06233954491547773
        size_b: 0.05247392130305267
        thickness: 0.0196883424926741
        pose: {x: 0.13156230310999315, y: -0.015417924251263933, yaw: 0.026032029335909534}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05634586979821987
        size_b: 0.04794795855836717
        thickness: 0.01649438363164523
        pose: {x: 0.05199503386797546, y: 0.09945664199652146, yaw: -3.018785213553105}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08371944625818625
        size_b: 0.05959374474719198
        thickness: 0.011816417382231569
        pose: {x: -0.0915173765133451, y: -0.012731608185175158, yaw: 2.3308198252278114}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09715535286289856
        size_b: 0.0873708775855077
        thickness: 0.01551671768327136
        pose: {x: -0.08434285444398279, y: 0.07092742587246767, yaw: -2.1770693800557064}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0848015763517467
        size_b: 0.05298884303704073
        thickness: 0.016386044087389414
        pose: {x: 0.06536335346021013, y: -0.06411196753684763, yaw: -1.2697619813865981}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06763358912395866
        size_b: 0.07343755586125539
        thickness: 0.010076203737951405
        pose: {x: 0.11326084721390414, y: 0.0738006648027641, yaw: -3.0096345215390805}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06486662907543672
        size_b: 0.04335150762110974
        thickness: 0.014017777474042314
        pose: {x: 0.06795455491073066, y: 0.011829836474232885, yaw: -2.1696298961442264}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09467740720289085
        size_b: 0.09386191818028995
        thickness: 0.01287736669657059
        pose: {x: -0.052754233826006414, y: 0.008373408093237639, yaw: 1.4760935080301616}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07728576985421294
        size_b: 0.052410481343817455
        thickness: 0.01517068055067455
        pose: {x: 0.047420977842895645, y: -0.09696221129910562, yaw: -1.3732758045554374}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057385717214295875
        size_b: 0.09823789910269232
        thickness: 0.017771410676262783
        pose: {x: -0.08157656700830372, y: -0.05604164165901694, yaw: -1.897054387436761}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07628484894630806
        size_b: 0.04054993041147685
        thickness: 0.015916713722310162
        pose: {x: 0.022022224548672836, y: -0.030225645500059656, yaw: 0.3929227876732182}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06983914017483137
        size_b: 0.04514314967053683
        thickness: 0.017538653886168966
        pose: {x: 0.03452336641278989, y: 0.06610828076400338, yaw: 0.04577641398459287}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07524908060192272
        size_b: 0.05195391237447029
        thickness: 0.01900092207742873
        pose: {x: 0.14398923316579895, y: -0.0038343260262877557, yaw: -1.8332847385300937}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053952414062968565
        size_b: 0.07833440202998485
        thickness: 0.015180429366104479
        pose: {x: 0.084165088340486, y: 0.09363348886291628, yaw: -3.0892909229314744}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05043985696487381
        size_b: 0.07850216148881488
        thickness: 0.017622328737578734
        pose: {x: 0.07707524685471948, y: 0.007017081952279125, yaw: -1.934905364872778}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041132100406891824
        size_b: 0.0900332335572723
        thickness: 0.016132005634167074
        pose: {x: -0.0673151170971647, y: 0.08257731401594876, yaw: 2.6723408460749845}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0854573611086551
        size_b: 0.04913145849891821
        thickness: 0.017659015534854466
        pose: {x: -0.12999874038812895, y: -0.09484314570559396, yaw: 1.9732451363973729}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07227366529668253
        size_b: 0.056241135097427876
        thickness: 0.018837959039527494
        pose: {x: 0.10000245798326107, y: -0.09654768915715232, yaw: 1.7952535463813897}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.043299349195449026
        size_b: 0.054755628163171775
        thickness: 0.01915782708718618
        pose: {x: 0.031483461131882606, y: -0.09191340197970782, yaw: -3.1254278029407754}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06496198474573674
        size_b: 0.042995027925838585
        thickness: 0.01132395748958822
        pose: {x: 0.09070184265802353, y: 0.07033353058043626, yaw: -0.605088054463299}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08410228813617876
        size_b: 0.059488022328369625
        thickness: 0.01006538916942986
        pose: {x: -0.041795568631899066, y: 0.018903854586586777, yaw: 1.1485038844949198}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.054798957536457575
        size_b: 0.06568142754737671
        thickness: 0.019422261767276062
        pose: {x: 0.03391875912700191, y: 0.020622692618212573, yaw: -0.09820103308519723}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05558595933763935
        size_b: 0.07317313217450397
        thickness: 0.014493816794465736
        pose: {x: -0.030249996370574413, y: 0.07433376534151986, yaw: -1.9374326953407643}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.060233694835193016
        size_b: 0.09879756525007516
        thickness: 0.011410377483047924
        pose: {x: -0.14296781644249887, y: 0.04913836966479109, yaw: 3.0033669965041607}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06339608523154944
        size_b: 0.07682266871422277
        thickness: 0.011791681618347745
        pose: {x: -0.016496965390240953, y: -0.07984105097709, yaw: -0.82166749187334}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09488300250503912
        size_b: 0.04178579821757696
        thickness: 0.018710365232403575
        pose: {x: -0.011078168053908793, y: 0.07879374598266894, yaw: -2.388155434515041}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0543248983606227
        size_b: 0.0862677631392548
        thickness: 0.016569020294868484
        pose: {x: 0.04412098489328603, y: 0.05836741326094125, yaw: 2.9666649015716535}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06112447250220659
        size_b: 0.042117221327115505
        thickness: 0.016991347426100138
        pose: {x: -0.1178345320337634, y: -0.06955036963357303, yaw: -1.927030673451497}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07246039324946721
        size_b: 0.09147053424354411
        thickness: 0.018080230029556013
        pose: {x: 0.04264402537786588, y: -0.10049511308149053, yaw: 1.4514239174073662}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04800578487474249
        size_b: 0.06328043057882388
        thickness: 0.013676842500552077
        pose: {x: 0.10885305994435575, y: -0.10307559292489733, yaw: 1.8762441150598361}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05218743900410136
        size_b: 0.0625037049269606
        thickness: 0.01925353713134788
        pose: {x: -0.04353117139852458, y: -0.11131494478384063, yaw: -1.4450318737327084}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05700224744848875
        size_b: 0.0763762847039787
        thickness: 0.017475886039814724
        pose: {x: 0.05552132279357703, y: -0.027207347796665674, yaw: -1.3863831125600654}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04001884678654495
        size_b: 0.060319649890817645
        thickness: 0.016722797004426932
        pose: {x: -0.01596448635416689, y: -0.02790318090505517, yaw: 1.2619122151692421}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.084078768066603
        size_b: 0.052197811795393956
        thickness: 0.016232918704014714
        pose: {x: -0.1322063146965586, y: 0.08966649116567298, yaw: -0.6598445744600787}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.06022820555209202
        size_b: 0.04645777576333348
        thickness: 0.016538460973839236
        pose: {x: -0.12252007063479275, y: 0.0530189664562801, yaw: -1.772832680311554}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0978865597731764
        size_b: 0.06434147875311096
        thickness: 0.013689868303891007
        pose: {x: 0.08569002801268336, y: -0.05825709551018353, yaw: -0.9886130032047911}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07929470735506619
        size_b: 0.07813642689548156
        thickness: 0.0125380474558545
        pose: {x: -0.059592889077712416, y: -0.011892788410417632, yaw: -3.1160286684389997}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07698561908161969
        size_b: 0.06225272190420292
        thickness: 0.013978631497281659
        pose: {x: 0.054130374234245826, y: 0.0043641570665569895, yaw: 0.8339635046258573}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05491092752817842
        size_b: 0.04026820481588213
        thickness: 0.01279312015496173
        pose: {x: 0.15212004181872765, y: -0.025420975291735672, yaw: 1.199148104665504}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.054738613839836275
        size_b: 0.08016336144601388
        thickness: 0.012645129269746957
        pose: {x: 0.044260292369352736, y: 0.06863913885049774, yaw: -0.36512936184954947}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06492325437985921
        size_b: 0.07223507680412722
        thickness: 0.01772564762117644
        pose: {x: -0.04131677180161654, y: 0.06897735292915963, yaw: 2.399493988265557}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.040999679118811964
        size_b: 0.08519780278334382
        thickness: 0.019437528978285053
        pose: {x: 0.013684656189962813, y: -0.03450884814255836, yaw: -0.21612463720958308}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0405949456587748
        size_b: 0.04621873268608098
        thickness: 0.012724970171146176
        pose: {x: -0.151323843040751, y: -0.104503947280102, yaw: -1.3385942082109197}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08360741331074567
        size_b: 0.0793818744518108
        thickness: 0.013238003045760388
        pose: {x: -0.002830161132904907, y: 0.09788532891331034, yaw: -1.1924511145901584}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06293687323838687
        size_b: 0.08825011332428404
        thickness: 0.014765626715888356
        pose: {x: -0.05344527985194836, y: -0.09446469798032822, yaw: -2.299534812458505}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09178255289938206
        size_b: 0.05837385173657145
        thickness: 0.013198347898120003
        pose: {x: 0.06028724534311558, y: 0.014995604084717618, yaw: 2.4909285617286185}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09439056659542648
        size_b: 0.0970137525547562
        thickness: 0.0118575343283728
        pose: {x: 0.11981604922388066, y: -0.08434830333238005, yaw: 1.1499606560237048}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09041130358784576
        size_b: 0.0801762961884766
        thickness: 0.010017938136947287
        pose: {x: 0.018296164240305085, y: -0.07205528943781099, yaw: -2.825360525261411}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07867788715905229
        size_b: 0.06747204181282491
        thickness: 0.01923016046026537
        pose: {x: -0.048336105019689546, y: -0.007460145904439178, yaw: 1.8253348114881875}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05532422227566883
        size_b: 0.043770418427525444
        thickness: 0.01359113421365055
        pose: {x: -0.08045590102957058, y: 0.04464585404347171, yaw: 1.2352539474050923}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08365240412217317
        size_b: 0.06777895731690373
        thickness: 0.014034076047001897
        pose: {x: -0.13662554719453857, y: 0.095052136538888, yaw: 2.5660257480764725}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0525872447642451
        size_b: 0.052532210969105174
        thickness: 0.013415190341643637
        pose: {x: -0.1379890027147067, y: -0.05503543253326382, yaw: 1.4914954247153496}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06011940835000911
        size_b: 0.04535938130957985
        thickness: 0.01317740911340461
        pose: {x: -0.09632998864519554, y: -0.023183776849526716, yaw: 2.9280597450456405}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0638050530368502
        size_b: 0.043471843846608696
        thickness: 0.014095824071051873
        pose: {x: -0.09457947313065362, y: 0.05671713398074854, yaw: 1.624486785085347}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05847800526279545
        size_b: 0.04447871871599074
        thickness: 0.0134573934462755
        pose: {x: 0.052098757849913885, y: -0.06908694383090373, yaw: 2.387971041541066}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06047976764936831
        size_b: 0.05491336583881329
        thickness: 0.01950766682778528
        pose: {x: 0.11225983885621485, y: -0.0638876978827052, yaw: -1.1630107561705243}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05834318427464722
        size_b: 0.06746651803700318
        thickness: 0.016131061538529425
        pose: {x: 0.07686855997343242, y: 0.01927498454084023, yaw: 0.7866728698089522}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07782956702389224
        size_b: 0.04194201716425197
        thickness: 0.013765467054964267
        pose: {x: 0.015738500099241284, y: 0.09062149385463712, yaw: -2.70668242308318}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06986616112355187
        size_b: 0.0740103137525984
        thickness: 0.010763270398914343
        pose: {x: 0.13639878795618943, y: 0.020647369732040503, yaw: 0.4702049037502021}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05874867071003875
        size_b: 0.08960783421044899
        thickness: 0.01134900307381645
        pose: {x: 0.0823078674539636, y: 0.08102099776315191, yaw: -1.4455703343752844}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08901021156706715
        size_b: 0.05975401659277069
        thickness: 0.010530912867361936
        pose: {x: 0.004533741932522345, y: 0.003874400117149901, yaw: 1.9971425553107185}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08602693362278499
        size_b: 0.058991912589678695
        thickness: 0.016047675377335292
        pose: {x: -0.039479971528151, y: 0.057335165723866606, yaw: -2.62822110323812}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04011308564287161
        size_b: 0.08430213961283743
        thickness: 0.019097857185269754
        pose: {x: 0.07046629208110558, y: -0.04510079441063716, yaw: -1.6919297021237876}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07682947491082634
        size_b: 0.08565898128183308
        thickness: 0.0170950589377483
        pose: {x: 0.11480464831375486, y: -0.014762752125394532, yaw: 2.5983115929429825}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06820644577376347
        size_b: 0.08396044931560351
        thickness: 0.01947827258133064
        pose: {x: 0.0019960146483908314, y: -0.09705616753292076, yaw: -2.9207619570757064}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05374255324772338
        size_b: 0.042490007375996126
        thickness: 0.013790445486821299
        pose: {x: 0.07358047688547494, y: 0.08557302475869025, yaw: -1.2517845158348662}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0558820662615747
        size_b: 0.08381204647775367
        thickness: 0.015860813747310153
        pose: {x: -0.054208523039578876, y: -0.03409499667130353, yaw: -2.232077355679372}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.043680580596646194
        size_b: 0.09495316144281893
        thickness: 0.01943742101638479
        pose: {x: 0.03904525313043897, y: 0.039039731128217486, yaw: -0.39326465365015206}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05895075260711585
        size_b: 0.09171598719843359
        thickness: 0.018467541735970455
        pose: {x: 0.11587179424012145, y: -0.11311477561637842, yaw: 2.0318422431675325}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05617638055337354
        size_b: 0.07368851185768542
        thickness: 0.011421573487245552
        pose: {x: -0.1522434194041585, y: 0.017391378058433826, yaw: 2.4600612932547463}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08495296515426437
        size_b: 0.06980261967766928
        thickness: 0.019657098209721828
        pose: {x: 0.01692373266349015, y: -0.049737419162901475, yaw: -2.2542032492577078}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04269746925300273
        size_b: 0.0918526148345905
        thickness: 0.014889154673254228
        pose: {x: 0.09908951832094204, y: -0.04104951571455418, yaw: -0.6771975298263468}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07046113244637522
        size_b: 0.09716399666332479
        thickness: 0.012723656991725136
        pose: {x: -0.05029705034080606, y: 0.0041585200488187535, yaw: -0.18556333156467542}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0953285492623179
        size_b: 0.07315009904275524
        thickness: 0.012073177068130596
        pose: {x: 0.09593001425305261, y: 0.03690105789649842, yaw: -0.7154106939151155}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05320367701973739
        size_b: 0.06374774051073348
        thickness: 0.013544168757787644
        pose: {x: -0.10759269345710777, y: 0.014741059482602348, yaw: 1.4155018431870428}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06637684728274251
        size_b: 0.058547377082550256
        thickness: 0.012510525978046364
        pose: {x: -0.00412431104616752, y: 0.042112785539004174, yaw: -2.708499973871523}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07678444852638855
        size_b: 0.06113051953523392
        thickness: 0.0187261176319395
        pose: {x: -0.13537545845772206, y: -0.08779256695423573, yaw: -1.6330254922532885}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044968594152286594
        size_b: 0.06343425366226536
        thickness: 0.013308854128593884
        pose: {x: -0.1440519319379483, y: 0.09462411721350174, yaw: -0.47436398856139395}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0636490930409576
        size_b: 0.06669673153608065
        thickness: 0.01824723874043415
        pose: {x: -0.049049100991497424, y: -0.09389915545744987, yaw: 2.095379996336675}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05884370523007378
        size_b: 0.061828177184262145
        thickness: 0.013419526232550143
        pose: {x: -0.12968644861879225, y: 0.06987030102188455, yaw: 2.077993207739077}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.053556428530859276
        size_b: 0.07799061351668046
        thickness: 0.016718940572956212
        pose: {x: -0.11766841480499676, y: 0.010025683984946389, yaw: -2.871184589715927}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06340707231879289
        size_b: 0.0630603772731775
        thickness: 0.016833399151765273
        pose: {x: 0.061389648191064045, y: -0.10191665528859113, yaw: 1.5634387165875845}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06873741993130338
        size_b: 0.09582967629213326
        thickness: 0.010381594398610373
        pose: {x: 0.0082408038011629, y: 0.10429244046439384, yaw: -1.520517242042419}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06636987717828624
        size_b: 0.05009016056850971
        thickness: 0.018096047321539726
        pose: {x: -0.11432197334598136, y: -0.09012501160420322, yaw: 1.5078836270901457}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04645864302285009
        size_b: 0.05759453402775977
        thickness: 0.015973854660979107
        pose: {x: -0.03388402171572756, y: -0.09232258494223783, yaw: 0.14529014692523434}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07166121547739726
        size_b: 0.05054865609297343
        thickness: 0.017897321519417225
        pose: {x: 0.12676211800260184, y: -0.09819563294551258, yaw: 0.7049184811845657}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0465155772000858
        size_b: 0.053009284794841086
        thickness: 0.012177464739522845
        pose: {x: 0.06329195079373838, y: 0.05431814577424114, yaw: 0.3620306572922316}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08279699605829363
        size_b: 0.06678447521857954
        thickness: 0.014454729294759886
        pose: {x: -0.012178265845700864, y: 0.026159683318176252, yaw: 0.630796529805508}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06258790926161913
        size_b: 0.04307768153620029
        thickness: 0.010142978705487096
        pose: {x: 0.1381169138760877, y: -0.005466428718935796, yaw: 0.951355091198506}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05511508011173917
        size_b: 0.08445432201140943
        thickness: 0.01730360368991097
        pose: {x: 0.058260356556998044, y: -0.0016158285891103574, yaw: -1.28897964134459}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.062428427794200596
        size_b: 0.04150766845146725
        thickness: 0.011360444431070075
        pose: {x: 0.0839042920061002, y: -0.10289737593725845, yaw: -1.7230836750065597}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09311704754753508
        size_b: 0.05101760981021777
        thickness: 0.019954565257807217
        pose: {x: 0.0820537849264772, y: 0.09215441481051292, yaw: 1.4907961338924824}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06840518999456718
        size_b: 0.04499831051266119
        thickness: 0.010783905399462479
        pose: {x: -0.11151889983335612, y: 0.08592697112457481, yaw: -1.1367317415275426}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05596969267400874
        size_b: 0.04701048218673872
        thickness: 0.011467719821760933
        pose: {x: -0.03863277159135844, y: 3.162816362005903e-05, yaw: 2.0557803800387644}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06748422963511852
        size_b: 0.040742445405385075
        thickness: 0.014914857351119613
        pose: {x: 0.1461660995138604, y: -0.09756107066536082, yaw: 1.7535583486382427}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06443887797684651
        size_b: 0.04289878383397094
        thickness: 0.016821640073035816
        pose: {x: -0.06692015508194613, y: -0.1001667302166949, yaw: -1.9185909941227832}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06943765093743905
        size_b: 0.07457228464161583
        thickness: 0.015097622071557296
        pose: {x: -0.12652498060352838, y: -0.010351917371067693, yaw: 0.6557719044014898}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04702574497941028
        size_b: 0.07984433923939056
        thickness: 0.019634691363381408
        pose: {x: 0.15437302216707005, y: -0.015039949597867572, yaw: -2.5920547609032067}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.050104678659004045
        size_b: 0.046995604479578484
        thickness: 0.012975075963828138
        pose: {x: -0.11879774339528633, y: 0.10199024594008901, yaw: 2.66000466402438}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05045211160228933
        size_b: 0.0963085468935306
        thickness: 0.018314942326044994
        pose: {x: 0.030146120411228168, y: 0.10645519670288982, yaw: 0.4244190666976846}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08660760638770632
        size_b: 0.05823148155787049
        thickness: 0.012916420279058748
        pose: {x: -0.11761603959948193, y: 0.02271747705276908, yaw: 0.05268328249297749}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06086285548282849
        size_b: 0.08537986946099843
        thickness: 0.010823183311127147
        pose: {x: -0.08674610745337095, y: -0.07918909007281645, yaw: 2.208751632395068}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08134697677370664
        size_b: 0.05424474551847766
        thickness: 0.010683424380529626
        pose: {x: 0.1001306286289278, y: 0.05244453308934022, yaw: -0.2749700019032688}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07358540702114265
        size_b: 0.07629130681543415
        thickness: 0.018893201508353413
        pose: {x: 0.07544730942570296, y: -0.02167133072420406, yaw: -1.185914765574034}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05114118535878057
        size_b: 0.07976688488101603
        thickness: 0.011242352874029264
        pose: {x: 0.04653419796188435, y: 0.05116030454967277, yaw: -2.646959036957811}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07156088521116663
        size_b: 0.04365424225751312
        thickness: 0.01810367343593046
        pose: {x: 0.02320483435972165, y: -0.07280343867612503, yaw: -0.22373369952969302}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.047390432192130974
        size_b: 0.05461676480193843
        thickness: 0.01797076869338083
        pose: {x: 0.1407248806355391, y: -0.11548525107184565, yaw: 0.8645627405480916}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08301491695199373
        size_b: 0.07414765780029378
        thickness: 0.01217725044463108
        pose: {x: 0.04670804669204742, y: 0.0015660602885480546, yaw: -1.6703190805977615}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07574518608009054
        size_b: 0.07563180476308302
        thickness: 0.010515550705379614
        pose: {x: -0.10110736297411038, y: 0.050808012470972275, yaw: 3.0119621347088232}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.046327139491276086
        size_b: 0.07007577723998368
        thickness: 0.017110233254474787
        pose: {x: -0.11188065595981757, y: -0.08045069913902045, yaw: -1.9643052976626554}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09775636702346358
        size_b: 0.05119731922100791
        thickness: 0.015255147411862433
        pose: {x: 0.10926063232825403, y: -0.021903294434987862, yaw: 1.4856712045065228}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04484736010207511
        size_b: 0.08448806008853063
        thickness: 0.01836127573291957
        pose: {x: 0.04588846873575665, y: 0.07270145506838277, yaw: -1.4312060940659075}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09216789928495704
        size_b: 0.052119851462124764
        thickness: 0.010144409319828919
        pose: {x: -0.030081648284512454, y: 0.08285756068031983, yaw: -1.3226419103449514}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04944043942747142
        size_b: 0.08195971123379178
        thickness: 0.010470996504035091
        pose: {x: -0.026377795876999843, y: -0.03591673156299598, yaw: -2.7359705001896586}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06088542691733634
        size_b: 0.08746448079692778
        thickness: 0.01595273340346423
        pose: {x: 0.02681093073326756, y: -0.08425073436500533, yaw: -2.165639113806963}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06534734425419064
        size_b: 0.08447951321679477
        thickness: 0.017181872094600176
        pose: {x: 0.11977899358272842, y: -0.01152529966953384, yaw: -2.819022232415655}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08340166097829195
        size_b: 0.04849325617513195
        thickness: 0.011922738835148734
        pose: {x: -0.01820264300613669, y: 0.06851303610287868, yaw: -0.9354458789047091}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.054546788197232535
        size_b: 0.0649845600095274
        thickness: 0.011504859080676326
        pose: {x: 0.12203783284585237, y: -0.10122100697674347, yaw: -0.18862120667891524}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.057824812860382144
        size_b: 0.08656842411420038
        thickness: 0.014106437101857602
        pose: {x: 0.1397804688649028, y: 0.055047677094256675, yaw: -0.30529848854555874}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08426008004088073
        size_b: 0.05024035639965359
        thickness: 0.016496772713324802
        pose: {x: -0.07099442396756965, y: -0.02562528128989404, yaw: 2.4778138406244734}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053440091289414064
        size_b: 0.059433965955449725
        thickness: 0.010057710572510228
        pose: {x: 0.04516278679179658, y: 0.04358517732664005, yaw: 1.9200470186470842}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07437370344565526
        size_b: 0.07831723363057537
        thickness: 0.011857936396363988
        pose: {x: 0.003427326571642769, y: 0.0019601947581119328, yaw: 0.8039086896764966}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09460106730723158
        size_b: 0.050912279004647114
        thickness: 0.015891007220538125
        pose: {x: -0.015424681608125074, y: -0.08297017598674675, yaw: 2.0241359632578098}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.060920375510388064
        size_b: 0.08419676483125575
        thickness: 0.017408011350510788
        pose: {x: 0.04311438505703559, y: 0.10940901904482969, yaw: -2.133081930842092}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.054024808333184786
        size_b: 0.06624742206106932
        thickness: 0.019300857655087725
        pose: {x: -0.09708046055770603, y: 0.07708399142658404, yaw: -0.7402324186803098}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.051073889964888465
        size_b: 0.07604479744898983
        thickness: 0.014005097330379697
        pose: {x: 0.13461555489076618, y: -0.09017333460964708, yaw: 1.7393824603660697}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0823323739382877
        size_b: 0.057623725794623826
        thickness: 0.017247437231473005
        pose: {x: 0.06975925709027578, y: -0.04907669875415131, yaw: 2.4128209685850424}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05246528805888777
        size_b: 0.044143032292652554
        thickness: 0.010732721541560632
        pose: {x: -0.09112730597990737, y: -0.07015556486432065, yaw: 1.1784455468884234}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05540582124759402
        size_b: 0.08682989630609614
        thickness: 0.018531091402922004
        pose: {x: 0.06205153270824412, y: 0.02763562668604308, yaw: -3.105551255153267}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06502694531659034
        size_b: 0.07436168929201727
        thickness: 0.011178764474074808
        pose: {x: -0.026783759846484095, y: 0.04468583836397236, yaw: -1.6347732446115744}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08838398203933981
        size_b: 0.096248983000014
        thickness: 0.010885721953418024
        pose: {x: -0.14434354522937912, y: -0.010594980251968922, yaw: 2.421709113255427}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.048334941866297464
        size_b: 0.06603200304455822
        thickness: 0.01449334577546781
        pose: {x: -0.01835917422813832, y: -0.07328401806372949, yaw: 2.8686938893145078}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06500848845937009
        size_b: 0.07282261534852316
        thickness: 0.013713663978806549
        pose: {x: 0.06565063189214958, y: 0.09867810175403617, yaw: 0.8636391009391327}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04394869713008572
        size_b: 0.0738204331176453
        thickness: 0.01798849696419489
        pose: {x: 0.09766445458189879, y: 0.09375048226190982, yaw: 0.8140063443544991}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07832654658597299
        size_b: 0.08619046470769019
        thickness: 0.011821377679563743
        pose: {x: 0.00822089730905895, y: 0.029385338760003238, yaw: 2.074460486780948}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041360111948517714
        size_b: 0.09438593229348753
        thickness: 0.014995766312769158
        pose: {x: -0.09089079305113025, y: -0.06718583743997066, yaw: -0.5967917915188115}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.055689221188469806
        size_b: 0.08449744257119207
        thickness: 0.017497820277482902
        pose: {x: -0.009592601566676134, y: 0.11229312835168288, yaw: 2.9967417724209877}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07647672790033874
        size_b: 0.05254679798313578
        thickness: 0.013560910406642283
        pose: {x: -0.10959664925145557, y: 0.048188826378358855, yaw: -0.49338357898762153}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0720807533277923
        size_b: 0.04449372177853105
        thickness: 0.018969585667755258
        pose: {x: 0.11028784343199494, y: -0.050598677791976486, yaw: -1.8339135222003253}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04514062900477174
        size_b: 0.06373370986766738
        thickness: 0.013339362394022093
        pose: {x: -0.0368291300297946, y: 0.06339933428230943, yaw: -2.859841165292921}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04969106565511948
        size_b: 0.05563144886228345
        thickness: 0.010951845665406662
        pose: {x: 0.1158612922896698, y: 0.04504345203733761, yaw: 0.8867619823086059}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06049428101339832
        size_b: 0.09901702569574275
        thickness: 0.017205543894516565
        pose: {x: 0.0023013182431462775, y: -0.03825739726061435, yaw: 2.5573114554973424}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.049056309030748854
        size_b: 0.0730486749348829
        thickness: 0.01608946122520764
        pose: {x: 0.11981889661489933, y: -0.10601536883393343, yaw: -2.2148996567177335}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0782682640931919
        size_b: 0.09167895913022131
        thickness: 0.01519992376640154
        pose: {x: 0.038165112472476496, y: 0.03642015540511534, yaw: 1.0754096066453016}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09270865529491318
        size_b: 0.055007334752594665
        thickness: 0.010192146592520714
        pose: {x: -0.05358495846843503, y: 0.02300463770024988, yaw: 2.447742263821664}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07391708660643637
        size_b: 0.08840140946867603
        thickness: 0.017596841263883126
        pose: {x: 0.03432414963528568, y: -0.10746515681092321, yaw: 2.1216089446230297}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05177450973769236
        size_b: 0.09206790435651768
        thickness: 0.014832313999196569
        pose: {x: -0.13130922264795417, y: -0.0629328506155832, yaw: -0.46787853932525447}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06300188058865708
        size_b: 0.06665380309826283
        thickness: 0.018128619789388564
        pose: {x: 0.05926671796549157, y: 0.1009885440530486, yaw: -0.058048463139456885}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05549179635428805
        size_b: 0.09905757808133825
        thickness: 0.011466404871550406
        pose: {x: -0.03532378122359886, y: -0.10844307328840226, yaw: -2.204496273410914}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.055082843321329
        size_b: 0.06667005219668523
        thickness: 0.0118210911038981
        pose: {x: -0.12998420904305927, y: 0.011285369416513934, yaw: 1.2360085336314643}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.042084091796826956
        size_b: 0.053537030620609036
        thickness: 0.019642347429475706
        pose: {x: -0.010983649182449123, y: -0.03170294020751928, yaw: -1.8270491300627552}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.04722284623643712
        size_b: 0.09228937911591822
        thickness: 0.019120038725027905
        pose: {x: 0.08947979619857979, y: -0.07655266069891707, yaw: 2.7085769508198503}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04672477394190896
        size_b: 0.06868666662957233
        thickness: 0.01675876112604481
        pose: {x: 0.15598187719615186, y: -0.0761366778196637, yaw: -2.561339230153635}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04739152160096271
        size_b: 0.08045054833147808
        thickness: 0.013324944013818693
        pose: {x: 0.08662525216516845, y: 0.1154758702776715, yaw: 0.43433678197359127}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05130180350864364
        size_b: 0.09903128805050156
        thickness: 0.01248928932644042
        pose: {x: 0.14945400357166208, y: 0.05991294189559681, yaw: -1.8983403267509211}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05258480516474125
        size_b: 0.049880498656134795
        thickness: 0.017748292729937082
        pose: {x: -0.03339452752572933, y: 0.04705827146682323, yaw: 2.3744006932487274}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05473442699079372
        size_b: 0.08216535842438424
        thickness: 0.01767436019266509
        pose: {x: 0.06925982883075624, y: 0.02110476608213749, yaw: -2.7664241400810385}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0956162948554384
        size_b: 0.07261161347134473
        thickness: 0.015590142813591324
        pose: {x: -0.10692239206147457, y: -0.030169543808965082, yaw: 2.470864636221541}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09883339746144565
        size_b: 0.07720433132078314
        thickness: 0.01811586412962734
        pose: {x: -0.10692457121540395, y: 0.07775999640952841, yaw: -2.0993499869435706}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04481365981836871
        size_b: 0.08005477958514276
        thickness: 0.010733808237631585
        pose: {x: -0.025523209079042555, y: 0.10502771660346122, yaw: -2.26978967290484}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05751539540650141
        size_b: 0.07112708067523144
        thickness: 0.01267078602143091
        pose: {x: 0.11601178899368156, y: -0.08704498383892897, yaw: -0.04605820327739352}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07878707748075665
        size_b: 0.08522984047612178
        thickness: 0.014845851640600122
        pose: {x: 0.020399301712229822, y: 0.09055967399117595, yaw: 0.6120766308411758}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06570239289591183
        size_b: 0.09461295374864095
        thickness: 0.015952242745993456
        pose: {x: -0.11497753627929558, y: -0.03354664094941895, yaw: 1.8326112509039127}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07420418306839666
        size_b: 0.08191685871716413
        thickness: 0.011197076851422178
        pose: {x: -0.09961532052299796, y: 0.10268270664022004, yaw: -2.886113624906887}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07508471979598202
        size_b: 0.07813012450484251
        thickness: 0.013325736806522806
        pose: {x: 0.09897107198339991, y: 0.012130229276190337, yaw: -1.572452410706631}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04128679024119768
        size_b: 0.07139841445107147
        thickness: 0.01714430074974274
        pose: {x: -0.08284668100450597, y: -0.0982804457317789, yaw: -2.5747984959532015}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08032440910138484
        size_b: 0.06037927496443108
        thickness: 0.015391800246430068
        pose: {x: 0.021806795331581696, y: -0.0008022270522251018, yaw: 2.740711484880701}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05291967709178251
        size_b: 0.054091701984903415
        thickness: 0.01835272633361018
        pose: {x: -0.05229139186176887, y: -0.01725707501160033, yaw: 0.3136696559768426}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.049586795295575165
        size_b: 0.05644354052152968
        thickness: 0.0156986364781715
        pose: {x: -0.14141549238241297, y: 0.052315664529203026, yaw: 1.8238592937956772}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08092183618305795
        size_b: 0.06449310355611043
        thickness: 0.0162819298835786
        pose: {x: -0.03898664557720888, y: -0.07710912090791179, yaw: 2.1510638985365107}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08540756577649841
        size_b: 0.07257147630612427
        thickness: 0.018704407984025895
        pose: {x: 0.0811175078374706, y: -0.028517442739816837, yaw: 2.6747630567603657}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04620234713999
        size_b: 0.08211538139266014
        thickness: 0.010833914814830752
        pose: {x: 0.15177962557350386, y: -0.04817067003152957, yaw: -1.9129563022335385}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05777506741489112
        size_b: 0.06517484119779861
        thickness: 0.01844954931877792
        pose: {x: -0.005628339056853734, y: 0.09511735220621166, yaw: -1.0077859457802667}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09190183318029607
        size_b: 0.052780707418793094
        thickness: 0.010566053474862598
        pose: {x: 0.07738389419858359, y: 0.08449622696639662, yaw: -1.231859812952812}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05190777993351546
        size_b: 0.057972446412266954
        thickness: 0.015962620451517646
        pose: {x: -0.1361018564726271, y: -0.05208140581725558, yaw: 0.06763367161845446}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08778165497967508
        size_b: 0.07510551642269522
        thickness: 0.01440096423733744
        pose: {x: -0.12560535862497202, y: 0.05892387679753368, yaw: 1.4647476229937828}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04800531747273915
        size_b: 0.0651976246938323
        thickness: 0.019329430479675117
        pose: {x: -0.010592293854894824, y: 0.028549847450382027, yaw: -0.9653700302812283}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05156206475233732
        size_b: 0.0947759430976205
        thickness: 0.012628166742628174
        pose: {x: 0.1519921553483122, y: 0.021783256725337805, yaw: -0.13228590130811746}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05587775821109059
        size_b: 0.061864175448072434
        thickness: 0.019387044148188898
        pose: {x: 0.06264732653863983, y: -0.09948608067471598, yaw: 1.494983996395331}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041921883630026524
        size_b: 0.06802458723195007
        thickness: 0.01692183385110664
        pose: {x: 0.07838612453691535, y: 0.01626365351169224, yaw: 1.730403565688305}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05113187828584943
        size_b: 0.07251225781296278
        thickness: 0.015658626439878528
        pose: {x: -0.1420058055207473, y: -0.0005522896114596165, yaw: -2.4894723128391925}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.056955600936646304
        size_b: 0.09406384890901923
        thickness: 0.013016737545976466
        pose: {x: 0.10596898297241639, y: 0.11196715295170617, yaw: 0.714857692982914}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04565519145820031
        size_b: 0.05571799010274832
        thickness: 0.011742685448310636
        pose: {x: -0.08825470528130612, y: -0.0662690781329435, yaw: 0.4543466725214014}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04125607788940678
        size_b: 0.06823417270732592
        thickness: 0.010818055840077485
        pose: {x: -0.142989356672348, y: 0.09778573254439966, yaw: -1.2204182041101994}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04754242358643097
        size_b: 0.09144292293472807
        thickness: 0.016314023893977025
        pose: {x: 0.13265842095946462, y: -0.09165288145057097, yaw: -2.467456386089652}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09481630192412246
        size_b: 0.045464565679677035
        thickness: 0.01870703941090124
        pose: {x: -0.028023325907413604, y: -0.056966692533687927, yaw: 2.0733582507923405}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09149375005168783
        size_b: 0.0485113034051584
        thickness: 0.011992041957588535
        pose: {x: -0.0820739205124837, y: 0.018988744885697705, yaw: 2.5131199637470463}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.09373065659131624
        size_b: 0.08651671192392862
        thickness: 0.016129207010395042
        pose: {x: -0.08240474803792565, y: 0.0011111895829942764, yaw: -0.9738380194981442}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04136631192146252
        size_b: 0.055477406869793265
        thickness: 0.019053617973990775
        pose: {x: 0.06596816123709709, y: -0.01826451621108484, yaw: -0.8561174165951817}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04189848256294094
        size_b: 0.0817430771951834
        thickness: 0.01719255608091218
        pose: {x: 0.13081928315390515, y: 0.031161781588786883, yaw: 1.8660911934558984}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.061743225807317524
        size_b: 0.06490821212228998
        thickness: 0.01821978000942877
        pose: {x: 0.04018977324850373, y: 0.043758837195296524, yaw: -1.8412268293615421}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07418622064197641
        size_b: 0.07216286217047871
        thickness: 0.013018971442616222
        pose: {x: 0.005468161596627136, y: -0.0957738663849505, yaw: 2.9622502038102674}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04490266049097724
        size_b: 0.0536302378596406
        thickness: 0.017221818141184467
        pose: {x: 0.06779503743588579, y: 0.1071024911484485, yaw: -1.7100846187598842}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05348064628671598
        size_b: 0.04969432135346802
        thickness: 0.01642445933726683
        pose: {x: 0.13319578571889654, y: -0.08532745802585268, yaw: 2.6907198584639485}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.059152680661564414
        size_b: 0.048979293520450023
        thickness: 0.017797164101499494
        pose: {x: 0.1312438287174864, y: -0.030322527896035394, yaw: -2.978312917464704}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06762544904263673
        size_b: 0.061261375276155605
        thickness: 0.015486195650322259
        pose: {x: -0.08211871256542712, y: 0.103110669434159, yaw: -0.4534126142615742}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.058493367020417415
        size_b: 0.09587724375618831
        thickness: 0.011742220681989154
        pose: {x: 0.12504397178925591, y: 0.023951650706328292, yaw: -2.5246460574370158}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04687824392365827
        size_b: 0.0491635220090246
        thickness: 0.015949688584085138
        pose: {x: 0.10326613625537148, y: -0.054804322580166806, yaw: -0.014232346069553703}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04148626972902171
        size_b: 0.04634809666639902
        thickness: 0.015498110645867397
        pose: {x: 0.054542571545925504, y: 0.08149563441579241, yaw: 2.943218483900192}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07066780723117788
        size_b: 0.061747891386602874
        thickness: 0.015591669046541218
        pose: {x: -0.02244605220454393, y: -0.04563841639635392, yaw: 0.25673120615766587}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08405007123329332
        size_b: 0.07260726526079522
        thickness: 0.017479058492435064
        pose: {x: 0.04592192973553584, y: -0.08967960722007041, yaw: 1.5267475151842467}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0674347664204396
        size_b: 0.05152946241365674
        thickness: 0.015136717706908893
        pose: {x: -0.10934115112129027, y: -0.08684204785253763, yaw: -1.8295895641211917}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05780597590232074
        size_b: 0.043967769180536395
        thickness: 0.018487190450875053
        pose: {x: -0.011443631223939616, y: 0.10476814858393095, yaw: -1.6984696324624562}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0885263727505885
        size_b: 0.0764102827509478
        thickness: 0.010432134958238942
        pose: {x: -0.09682281450265337, y: 0.04723548642747375, yaw: 0.8916648989875311}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04766742688335655
        size_b: 0.06097822414991779
        thickness: 0.01042623773546724
        pose: {x: 0.03792103911481087, y: 0.006616831776481147, yaw: -0.039500975511300496}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08072027042655759
        size_b: 0.05265342902974403
        thickness: 0.012453868869273585
        pose: {x: -0.12214266517960984, y: 0.06216728006447396, yaw: 0.018361181953064687}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04518773826865713
        size_b: 0.06884191841170004
        thickness: 0.01089887630388111
        pose: {x: 0.09679713599577408, y: 0.03935802055435611, yaw: 1.7488517848110074}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04886263858380213
        size_b: 0.08605862045272232
        thickness: 0.016560357317623654
        pose: {x: -0.12293826339858148, y: 0.021924381305789303, yaw: 3.042587331054894}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08857386138011969
        size_b: 0.08573476706925318
        thickness: 0.013343640407755748
        pose: {x: 0.028519361393706616, y: -0.019237509267803224, yaw: -1.6227559127838926}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04524537940423863
        size_b: 0.04093598747714359
        thickness: 0.016377876636844067
        pose: {x: 0.10566380655695895, y: -0.018669261076562003, yaw: -1.4770096970729358}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08106392533451455
        size_b: 0.05085067053848223
        thickness: 0.013962211717315622
        pose: {x: 0.025509390384838453, y: 0.07506933830099925, yaw: -1.3637007087493354}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06107417277136258
        size_b: 0.08167805148983379
        thickness: 0.012840946337479883
        pose: {x: -0.02573356173590561, y: 0.02567419898460256, yaw: -1.0121253716423175}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06132213858597453
        size_b: 0.04885771033101173
        thickness: 0.015422353667957456
        pose: {x: 0.14433549670591433, y: 0.043320637308722196, yaw: 2.5953340371981914}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.067023935026608
        size_b: 0.04915554045659494
        thickness: 0.01847429126660012
        pose: {x: 0.0990722750074749, y: 0.10066601503171145, yaw: -1.1654706107564414}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05588244675548505
        size_b: 0.04390748681287603
        thickness: 0.013818665187992133
        pose: {x: 0.14345123534992463, y: 0.03923431828160191, yaw: 2.4224294420808254}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09860539077677072
        size_b: 0.07474009720427084
        thickness: 0.01376937209947833
        pose: {x: 0.09485643311372283, y: -0.027453079674585178, yaw: -1.7240347519816877}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05944526612300509
        size_b: 0.09027801368917288
        thickness: 0.014690023295563206
        pose: {x: -0.0767138311453856, y: 0.0894584263235075, yaw: 0.6012010515705639}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05071193457518194
        size_b: 0.06792654792609855
        thickness: 0.015352984782819799
        pose: {x: 0.07191458665910364, y: 0.12243303698278812, yaw: 1.173510096429796}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04539325602509055
        size_b: 0.06665469363656597
        thickness: 0.017437637005038573
        pose: {x: 0.06977653099193662, y: 0.05053319329313749, yaw: -0.7009730704984056}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04092949900990601
        size_b: 0.09201698795648781
        thickness: 0.011773191303269212
        pose: {x: -0.11697910365386072, y: 0.00839328295695162, yaw: 1.6278210567728095}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.046860727963580893
        size_b: 0.055715794265316934
        thickness: 0.01080479938694964
        pose: {x: -0.003756028354599302, y: 0.11455071629934882, yaw: 1.0599508614527018}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08046494393903009
        size_b: 0.09618897633225537
        thickness: 0.017041445847700946
        pose: {x: -0.01121349800536306, y: -0.0032704589113559945, yaw: -0.44246768897583033}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0874051824128343
        size_b: 0.0779946596191184
        thickness: 0.010822023215657157
        pose: {x: -0.10341714704995866, y: -0.09139256720053496, yaw: 1.1696326939223365}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.042139257064895845
        size_b: 0.09093791401951812
        thickness: 0.01872248448214254
        pose: {x: 0.15911748740675155, y: 0.01146029299200807, yaw: 1.3814829962366213}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05370711615738853
        size_b: 0.07806467018771227
        thickness: 0.011869781045376022
        pose: {x: -0.11257158542944495, y: -0.042860783992189816, yaw: -0.16308185794457275}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0937120991864826
        size_b: 0.06391208739427298
        thickness: 0.011018158827408227
        pose: {x: 0.06484494509201064, y: -0.061575271267729895, yaw: 0.9469490897910937}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05710235898226043
        size_b: 0.06931624887330927
        thickness: 0.018883484018912336
        pose: {x: 0.1515171688369475, y: -0.0813305537295669, yaw: -2.7344241983766633}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04570861499157582
        size_b: 0.05393077120108958
        thickness: 0.01807687249527616
        pose: {x: -0.0383245253792575, y: -0.034732876358969884, yaw: 1.8547075173885306}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09796233575819858
        size_b: 0.055520512731322455
        thickness: 0.015018638669871867
        pose: {x: -0.11228689469757296, y: 0.07723122165750584, yaw: 0.9426635727050776}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04150483878264901
        size_b: 0.0717005147183134
        thickness: 0.01617671351638999
        pose: {x: 0.08241004000955292, y: 0.01720745001097307, yaw: 1.312959627532491}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07798127965252417
        size_b: 0.07524068493237956
        thickness: 0.015434197978007822
        pose: {x: 0.01975870260458211, y: 0.10233209447050752, yaw: 2.8797038620248827}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04681104529482836
        size_b: 0.04461784669063408
        thickness: 0.011130984058248175
        pose: {x: 0.004968314186295675, y: 0.01118694338659662, yaw: 0.546802328830168}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.059845008287831444
        size_b: 0.07110035210711901
        thickness: 0.015222834659778462
        pose: {x: -0.020153095561714768, y: 0.0208540573845378, yaw: -0.8881092628110983}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08225589545286294
        size_b: 0.07988364852207888
        thickness: 0.013223797549718724
        pose: {x: 0.06831549819791116, y: 0.10430623756756015, yaw: -1.7362262106105968}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08918758755822642
        size_b: 0.07091147246636748
        thickness: 0.010655202230386759
        pose: {x: -0.11072801129819253, y: 0.10916702684397304, yaw: 0.6196780439271214}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05281809994626279
        size_b: 0.048949500693980345
        thickness: 0.018986890723214744
        pose: {x: 0.14293110907289236, y: -0.023203538121899344, yaw: 2.419736423216107}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08682115530737634
        size_b: 0.04024494174519233
        thickness: 0.018952723679662754
        pose: {x: 0.06927523215043288, y: -0.038092065826806396, yaw: -0.697679824610169}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07077657081624036
        size_b: 0.05151610054880814
        thickness: 0.011796849531393124
        pose: {x: -0.0555542549002203, y: -0.0741437419893251, yaw: -2.3651045747055517}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06518492521819512
        size_b: 0.0503076663588412
        thickness: 0.019733111523928343
        pose: {x: 0.14710738726634615, y: 0.036578945121903086, yaw: 1.6988105955130406}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06687770017600682
        size_b: 0.09882606301088234
        thickness: 0.015793265480541482
        pose: {x: -0.12395119781979212, y: 0.020633966768738715, yaw: -1.3650515080510526}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06278854169926376
        size_b: 0.09809864427639753
        thickness: 0.018475327628937627
        pose: {x: 0.09102590971719163, y: 0.03537203758728849, yaw: -2.693869014927097}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0415963771252918
        size_b: 0.08649375558756975
        thickness: 0.013682978006871504
        pose: {x: 0.07830885924563444, y: 0.001009410483438944, yaw: -0.6376280083176078}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0724797472184282
        size_b: 0.08279165901399405
        thickness: 0.018896435682450294
        pose: {x: -0.10644847883721922, y: 0.0845375223113455, yaw: -0.4262132296852328}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06641459783986438
        size_b: 0.040682439559576525
        thickness: 0.010807345719476617
        pose: {x: 0.14659561496631515, y: 0.004117169859107421, yaw: 1.4816720259567981}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04620879344549931
        size_b: 0.06443775197021168
        thickness: 0.018493964961377143
        pose: {x: -0.02881552315941157, y: -0.10234619229370344, yaw: -1.8113388782231021}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06200107935032837
        size_b: 0.08312736443094573
        thickness: 0.012424470363303583
        pose: {x: -0.09893111384374535, y: -0.1138555606596656, yaw: -2.1021409822308272}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05255091835701279
        size_b: 0.09833358714986798
        thickness: 0.011637535450448482
        pose: {x: 0.012301783679971284, y: 0.011973479199581888, yaw: 1.714333732609087}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.062404540683161557
        size_b: 0.0662565945594923
        thickness: 0.010861135156293335
        pose: {x: 0.08495987621788434, y: 0.0625703803147141, yaw: -0.7832259219651405}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.043044929489653376
        size_b: 0.08530257237078637
        thickness: 0.012651445074740706
        pose: {x: 0.01987248427635139, y: 0.10105542151211576, yaw: 1.0164520736608624}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06088581876486401
        size_b: 0.0785379225619578
        thickness: 0.010138631985262854
        pose: {x: -0.09145645003746193, y: -0.009869015116404006, yaw: 1.0669645594634574}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.0753205201376711
        size_b: 0.06864441016026283
        thickness: 0.010978959245835869
        pose: {x: 0.13498802262448048, y: -0.01906046152710407, yaw: 1.4712964149334464}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06885385137640782
        size_b: 0.06832030019874352
        thickness: 0.011315144549386697
        pose: {x: -0.07340760606174986, y: 0.09182720799949376, yaw: 2.78969492653692}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.050144789616438035
        size_b: 0.08620432728438943
        thickness: 0.013574852561172857
        pose: {x: -0.040374070701623105, y: -0.10328956384584044, yaw: -1.127879920797782}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0450342338948497
        size_b: 0.07833150641770209
        thickness: 0.015000170693435726
        pose: {x: 0.09438872912025362, y: 0.07462283145046988, yaw: -0.9862958191356173}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0474836363326736
        size_b: 0.06131286804768969
        thickness: 0.014681690746223504
        pose: {x: -0.0017458975789999519, y: 0.022621748156617598, yaw: 0.22473413611416015}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04956425520738169
        size_b: 0.07923108472897762
        thickness: 0.017113947377093184
        pose: {x: 0.01824607519412815, y: -0.0966190545066476, yaw: -2.555112799253567}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05875338006436008
        size_b: 0.06413237270777192
        thickness: 0.01411061712786061
        pose: {x: -0.07642995062812645, y: 0.023317990184375276, yaw: 0.9403503482496118}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05758593495511442
        size_b: 0.049867085239235096
        thickness: 0.010820900472353623
        pose: {x: -0.11640241196943081, y: -0.09206193901781484, yaw: -1.7945517552651105}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06202644080128698
        size_b: 0.06743328533493131
        thickness: 0.010272335943572986
        pose: {x: -0.146087169272347, y: 0.023922941111762186, yaw: 0.07051916153567417}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.09276631496051636
        size_b: 0.05765436530994632
        thickness: 0.010427063839230633
        pose: {x: -0.12051727603014165, y: 0.005268189427290598, yaw: 0.6722731075117454}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.0466344842128195
        size_b: 0.07914653125674279
        thickness: 0.010613700865453834
        pose: {x: 0.008076530526139712, y: 0.018301367053156097, yaw: 2.0943710105320044}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04324089353609095
        size_b: 0.09775429973245707
        thickness: 0.01237103840407325
        pose: {x: 0.04705030038831162, y: 0.0917397872048469, yaw: 1.1053601384448388}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.044845667908351164
        size_b: 0.04180705244859687
        thickness: 0.012588767519278498
        pose: {x: -0.06979694300953879, y: 0.07517771572094166, yaw: 1.6628265265678426}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09136202473388455
        size_b: 0.043830703355802955
        thickness: 0.013451490538354571
        pose: {x: 0.1265168748098028, y: 0.06883316171659096, yaw: 1.7825515314498874}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.049821675456742334
        size_b: 0.05080529297737805
        thickness: 0.017399418416533412
        pose: {x: 0.01863544335127726, y: -0.07120037540172332, yaw: 0.011569404182060428}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0662948012485947
        size_b: 0.07424435696797299
        thickness: 0.017307311403144295
        pose: {x: 0.09123053837534073, y: -0.042168290933046894, yaw: 0.4540336745950606}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04103368549142188
        size_b: 0.06683537454329484
        thickness: 0.013747856301982664
        pose: {x: -0.14862306187711713, y: -0.08355742510508493, yaw: -1.0733727243109858}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06433839922521771
        size_b: 0.04425436943479218
        thickness: 0.013613861517823924
        pose: {x: -0.06276390305788003, y: -0.04778712157326334, yaw: -2.047946464127542}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06453067275082149
        size_b: 0.04263213233078087
        thickness: 0.012364482382164413
        pose: {x: -0.0679004863573194, y: 0.012074545228937555, yaw: 0.22149550702096343}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.041525769103632273
        size_b: 0.05985933526518926
        thickness: 0.012106709526651108
        pose: {x: -0.1236737152268915, y: 0.08541204207469216, yaw: -1.6106909200056392}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.052720038924413765
        size_b: 0.05629219527365893
        thickness: 0.014904444629167249
        pose: {x: -0.09672800419030012, y: -0.04547972420216585, yaw: 0.6207897675569245}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08007524263949295
        size_b: 0.0718654193480428
        thickness: 0.012082105868119591
        pose: {x: 0.13087855477791316, y: -0.0859755140443374, yaw: -0.29709540393636935}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04551412243292064
        size_b: 0.07697491586468412
        thickness: 0.01379539065480314
        pose: {x: 0.08956591554851248, y: 0.09563032739870894, yaw: -1.011000592267321}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04172504541086461
        size_b: 0.08265590727686083
        thickness: 0.015799365636907436
        pose: {x: -0.049594096359057024, y: 0.0864785033881664, yaw: 0.39370361601239745}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06333325840223551
        size_b: 0.0954107401149992
        thickness: 0.01668789513041787
        pose: {x: 0.036092434345920445, y: -0.010369892368657957, yaw: 0.580735233201616}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0751787796473507
        size_b: 0.04481122494606557
        thickness: 0.01969170452320405
        pose: {x: -0.015565099160614965, y: -0.08194678648371669, yaw: -1.123152148071763}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04178097754038506
        size_b: 0.09819430674570302
        thickness: 0.01461502708952533
        pose: {x: 0.031040490128536602, y: -0.08502443621094108, yaw: 3.0976737056456862}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.07624660510370296
        size_b: 0.049538922920639356
        thickness: 0.01132816048281085
        pose: {x: 0.1011281811182895, y: 0.047977465355245386, yaw: -2.5711409489964416}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05385016558441348
        size_b: 0.08050495294453096
        thickness: 0.012992852654956102
        pose: {x: 0.04371588152951589, y: 0.08980431270400355, yaw: -0.2757907703271001}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.048500732152368206
        size_b: 0.07165545247695188
        thickness: 0.019354440275198163
        pose: {x: 0.14032692831612426, y: -0.008501274003124499, yaw: 2.5794969404142574}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08665161260048562
        size_b: 0.05518685834610426
        thickness: 0.011083912702047304
        pose: {x: 0.02911064827096932, y: -0.07145460110762884, yaw: -1.5830326040489835}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04942623316263266
        size_b: 0.09390594803710703
        thickness: 0.015502961572705809
        pose: {x: 0.08027821179810923, y: 0.11727683477622222, yaw: -1.424862447233101}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06380908438747035
        size_b: 0.04379418058729199
        thickness: 0.01721921787796043
        pose: {x: -0.037350645481914996, y: 0.037765428435004356, yaw: -1.8076610330459526}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08378286074486202
        size_b: 0.04249381796035789
        thickness: 0.010130965452219145
        pose: {x: 0.0393165840303131, y: 0.003829367598127964, yaw: 2.5500029587153676}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.050154227051532385
        size_b: 0.09084474563174096
        thickness: 0.01901276550695498
        pose: {x: 0.15556077608997895, y: 0.06355133103498779, yaw: -1.3444823189918589}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07764267063164537
        size_b: 0.05026097445516698
        thickness: 0.011213579579717014
        pose: {x: 0.12956371701176525, y: -0.08969369998635751, yaw: -3.0250420119149455}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.062423982033805926
        size_b: 0.08901086356447407
        thickness: 0.019026209669213943
        pose: {x: 0.021827919147039614, y: 0.056908994552663954, yaw: 0.24685159622619546}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08181193289610639
        size_b: 0.06796725965828435
        thickness: 0.011380374592492708
        pose: {x: -0.03015300291003041, y: 0.10531782729282664, yaw: 0.7556758615346708}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04310245448708469
        size_b: 0.054351910019367136
        thickness: 0.011301538329144125
        pose: {x: -0.03142375775668335, y: 0.03352784484992233, yaw: 1.1191401378229617}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06019996747488532
        size_b: 0.09221344921020014
        thickness: 0.01252929173882505
        pose: {x: 0.11595182798449993, y: -0.011011638006419504, yaw: 2.616446846037083}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.057191205217979636
        size_b: 0.062477201812147505
        thickness: 0.010684787530466994
        pose: {x: -0.12774707181978343, y: -0.043240831249252806, yaw: -2.160871753843484}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08259911261989436
        size_b: 0.05189107467415338
        thickness: 0.014827693817459988
        pose: {x: 0.01359119798487951, y: -0.015915933757251408, yaw: -0.5541221472482998}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07971633646155318
        size_b: 0.09039214259668649
        thickness: 0.01664165856579656
        pose: {x: -0.1402017079726188, y: 0.04858034457751767, yaw: 2.803693732845324}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.044206504321647834
        size_b: 0.0684863032809216
        thickness: 0.0167965770928091
        pose: {x: 0.06866730058890613, y: -0.09972803679931805, yaw: -0.09089622169546674}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042800443290427835
        size_b: 0.06711427845272501
        thickness: 0.018091867851127003
        pose: {x: 0.017079138396493998, y: -0.09558632520302576, yaw: 1.6465854287909734}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.052165775268238256
        size_b: 0.07504317641689459
        thickness: 0.011990753250576643
        pose: {x: -0.05118434813897585, y: -0.015395915679827926, yaw: 3.015323376402397}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05433773701466953
        size_b: 0.08196102395123792
        thickness: 0.013105324284663572
        pose: {x: -0.13069120098911835, y: -0.05817794737293304, yaw: -0.7352119713180238}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05298272041056139
        size_b: 0.08645581402773508
        thickness: 0.010299698860713262
        pose: {x: -0.0036677594145111125, y: -0.07766302903309016, yaw: -0.7520144759428535}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0819513542252345
        size_b: 0.05750093037969879
        thickness: 0.018235781085035138
        pose: {x: 0.05000933383346742, y: 0.07071035167512943, yaw: 2.709912600916172}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04698044272792839
        size_b: 0.04057379281815875
        thickness: 0.019577106917809887
        pose: {x: -0.12200815460832358, y: -0.00395284595586648, yaw: 1.620434198813821}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05695910999107416
        size_b: 0.04121886988584975
        thickness: 0.01804664963216266
        pose: {x: -0.14822626312231765, y: 0.06287128447522874, yaw: 2.468352792677206}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08301228962192855
        size_b: 0.040741005994525945
        thickness: 0.010128073374986562
        pose: {x: 0.05590338368060714, y: -0.03453702750433779, yaw: 1.159935107379555}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05879317534001616
        size_b: 0.04596346653538857
        thickness: 0.016544712216839397
        pose: {x: 0.005759788794823029, y: 0.01321327111819176, yaw: -0.5954346349229964}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07414943302719895
        size_b: 0.05476654422044018
        thickness: 0.014627617222855022
        pose: {x: -0.05184539749952835, y: 0.06378207355605096, yaw: 1.0583249937403956}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.06788882460821923
        size_b: 0.0684597246515376
        thickness: 0.011561096363583448
        pose: {x: -0.14231897228663282, y: 0.00244636334181228, yaw: 0.2247669287803622}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05277887473011675
        size_b: 0.07820103161217123
        thickness: 0.016854300739560353
        pose: {x: 0.10439100388626603, y: -0.04130976360778891, yaw: -3.095943476021246}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.047174850169315476
        size_b: 0.07410089026204619
        thickness: 0.0182785755792803
        pose: {x: 0.1350457575687822, y: 0.014926716076155033, yaw: 1.2836567390895075}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09723724745736329
        size_b: 0.07910610132207259
        thickness: 0.015874490339086698
        pose: {x: -0.02278305945526124, y: -0.042757593787123446, yaw: -2.658281729528012}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06799362171275003
        size_b: 0.05464651072088859
        thickness: 0.011725508860753724
        pose: {x: -0.029274993240534397, y: 0.1023449756924096, yaw: 0.7663097101278553}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08255036840486135
        size_b: 0.07605675687304332
        thickness: 0.015886303534080708
        pose: {x: -0.15015310529710604, y: -0.10001664621362624, yaw: 0.4660305351955878}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0703127550182773
        size_b: 0.0671986907858968
        thickness: 0.019500239608096645
        pose: {x: -0.01733929490159925, y: 0.041628915349566, yaw: 1.7512832564505185}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07649349023042049
        size_b: 0.0497941460328976
        thickness: 0.01873265172212623
        pose: {x: -0.12860540948586152, y: 0.09485280697528094, yaw: 0.22395366764192914}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09660265079220419
        size_b: 0.07916950509066314
        thickness: 0.018908822873750883
        pose: {x: 0.0777973077853549, y: 0.06389888211522679, yaw: -2.6488048684221828}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.0942833937170854
        size_b: 0.04927859343620011
        thickness: 0.010876044292278746
        pose: {x: -0.005446764547426264, y: 0.01767506485049386, yaw: 2.717027612436654}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08691106808608429
        size_b: 0.0424185109921006
        thickness: 0.016742864855398158
        pose: {x: 0.15807384262362675, y: 0.03151012911403907, yaw: 1.5662200752886282}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07703730572142925
        size_b: 0.06819627248528316
        thickness: 0.010729078487732411
        pose: {x: -0.13523986870796623, y: 0.006425262335634868, yaw: 2.7386785066283954}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04506160016190948
        size_b: 0.04978391247355192
        thickness: 0.011863704925211355
        pose: {x: 0.08302626850229153, y: -0.04338223655137287, yaw: 2.664071548526376}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0516977232348974
        size_b: 0.040112855633305626
        thickness: 0.011660491810376688
        pose: {x: -0.013271478541314668, y: 0.10056852558805826, yaw: 2.0939384646742623}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07509893280884217
        size_b: 0.07425299307553918
        thickness: 0.017705224558453893
        pose: {x: -0.12099661771070647, y: -0.0883917275659458, yaw: 1.4633931757860292}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07175819427354255
        size_b: 0.0470654642785084
        thickness: 0.016834434906749213
        pose: {x: 0.07956289968361344, y: 0.043741077056056676, yaw: -0.27182268777903484}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.06153312377622803
        size_b: 0.05168769017946273
        thickness: 0.018391923000771616
        pose: {x: -0.044064861911640496, y: -0.06763184487922398, yaw: 2.9288567231395675}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05932678273614748
        size_b: 0.059963569935929315
        thickness: 0.017101346570513837
        pose: {x: 0.08399543532174879, y: 0.11047660126354641, yaw: 0.13698630672875378}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.06882480313159521
        size_b: 0.06363970091811835
        thickness: 0.018877600807833662
        pose: {x: -0.12206542454802585, y: -0.09388557350752683, yaw: 0.09008225410943638}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04471878513836609
        size_b: 0.09544478997889527
        thickness: 0.013192578256809463
        pose: {x: -0.08576615840144913, y: -0.006213820395257363, yaw: 1.7737189876924537}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04361262684701097
        size_b: 0.07927346440984104
        thickness: 0.013063226328684865
        pose: {x: 0.07077422159334609, y: -0.041440044260719636, yaw: -1.7418054130676517}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.07138220706676013
        size_b: 0.06888586072147895
        thickness: 0.01813261779271906
        pose: {x: 0.06054564974263017, y: 0.03761727020779275, yaw: -2.290074007472108}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07746100738043979
        size_b: 0.08438624357225907
        thickness: 0.018283958333482876
        pose: {x: -0.010107461416445668, y: -0.08725228986228495, yaw: 1.4373076433811187}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06164800573708418
        size_b: 0.04623468341471394
        thickness: 0.01762414240595304
        pose: {x: -0.09386037925193169, y: 0.09604549037780592, yaw: -0.36490963822647027}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0644608863512588
        size_b: 0.082894730581603
        thickness: 0.018053600557190665
        pose: {x: -0.028932605626805274, y: 0.014956241495791694, yaw: -0.8014894578545539}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06467264940611855
        size_b: 0.04157423573770616
        thickness: 0.01432684678508387
        pose: {x: 0.1454206133891252, y: -0.049311598891611255, yaw: -0.521518375806318}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05803443988306091
        size_b: 0.07003595658661278
        thickness: 0.01570184959420799
        pose: {x: 0.12425541251847062, y: -0.10153661153895496, yaw: 0.7189154482350131}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0521294074722002
        size_b: 0.07796735130593194
        thickness: 0.01592803533887904
        pose: {x: -0.108521812515519, y: 0.0958285812190909, yaw: 2.9204929577808763}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05148938411297701
        size_b: 0.04827820716904323
        thickness: 0.014635940754842484
        pose: {x: -0.08487527138442122, y: 0.0168261762189566, yaw: -3.0930427432406704}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08689712244779413
        size_b: 0.05082743970900146
        thickness: 0.016906560107751583
        pose: {x: 0.12131166757368925, y: 0.04584893745526897, yaw: -0.8545760280071972}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.049305624716574285
        size_b: 0.055885635228795166
        thickness: 0.017776207400463883
        pose: {x: -0.14995393218411276, y: 0.04867430057087388, yaw: 2.8724146753224957}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07988124993638113
        size_b: 0.05275462513229137
        thickness: 0.019168464170378118
        pose: {x: -0.12206149304087102, y: -0.04592178045398959, yaw: -1.2287452243729136}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.041485816047520094
        size_b: 0.05228725129690688
        thickness: 0.019608252354667545
        pose: {x: -0.03607079057554907, y: 0.08278595297489805, yaw: -1.036946906718625}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04110471552266624
        size_b: 0.09795200913890761
        thickness: 0.012181596713809511
        pose: {x: -0.16381128537066092, y: 0.10258701754226385, yaw: 2.496315374101778}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.0811636128177859
        size_b: 0.09091420108531495
        thickness: 0.01822571709953534
        pose: {x: 0.009098610956892995, y: -0.04830321199718962, yaw: 2.8304019636690496}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06558933585706443
        size_b: 0.07271648398153838
        thickness: 0.017693450761083224
        pose: {x: 0.10183427262958203, y: -0.06006713699992912, yaw: 0.02118152375365101}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07110535302796482
        size_b: 0.0985599111646687
        thickness: 0.018228084969620566
        pose: {x: -0.12874760279597403, y: -0.0671343784927276, yaw: -0.5838848455352723}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.057733219214500565
        size_b: 0.07891429091537581
        thickness: 0.012210384228205636
        pose: {x: 0.0393481280371694, y: 0.10943177932187652, yaw: 1.256313997003124}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.052717506602776555
        size_b: 0.0974309724466576
        thickness: 0.011559093245996776
        pose: {x: 0.058387913256642554, y: 0.031650198063833596, yaw: 3.126754721929273}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07837587810801705
        size_b: 0.09881270227320649
        thickness: 0.016317163489019952
        pose: {x: -0.0559573497626966, y: 0.06389422947748585, yaw: 1.2874197550681945}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05544750341389298
        size_b: 0.08312863238948426
        thickness: 0.019718223589933432
        pose: {x: 0.13554131982639836, y: 0.03578696346413733, yaw: -0.6442830787120002}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.045273639311612504
        size_b: 0.09699546563184233
        thickness: 0.01466755242625391
        pose: {x: 0.10616256987555131, y: 0.0798401668177452, yaw: -1.5919549667079604}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.046587719349514604
        size_b: 0.05904305532761746
        thickness: 0.010787364310247688
        pose: {x: 0.03740828353185077, y: -0.05779221498091337, yaw: -3.0726630819445515}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09119059545424937
        size_b: 0.08228472621039129
        thickness: 0.012476755221328574
        pose: {x: -0.03592213024141849, y: -0.05639855496560199, yaw: -1.2123161945837726}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.08570913905012145
        size_b: 0.07346555937148216
        thickness: 0.01054380167219729
        pose: {x: 0.11008778398096186, y: -0.06761159845183984, yaw: -1.402003523743519}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04428044704817637
        size_b: 0.051821330089680206
        thickness: 0.011215210584573001
        pose: {x: 0.015029970909936836, y: 0.10286857598055177, yaw: 1.9389868800668166}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.061662999051125586
        size_b: 0.09393699466399563
        thickness: 0.013567859919617531
        pose: {x: 0.14704047281275576, y: -0.0687134983709242, yaw: -1.26037234056127}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05769059614692066
        size_b: 0.05647985298480777
        thickness: 0.019598829027545832
        pose: {x: -0.12515567569963323, y: 0.003849163224232427, yaw: -2.448664277469361}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07287036121977188
        size_b: 0.07331976713231173
        thickness: 0.014019370556695231
        pose: {x: -0.04241456975249472, y: 0.05553099815428855, yaw: 0.14267203860029465}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06205794869758219
        size_b: 0.057223271520913194
        thickness: 0.015098091310020108
        pose: {x: 0.11025497586419558, y: 0.022716866477697727, yaw: 2.456402470016794}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04585348084983619
        size_b: 0.09714957452332701
        thickness: 0.013018652124149108
        pose: {x: -0.03263291554052339, y: -0.07028776398320086, yaw: -3.0755128430961154}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05849906488470742
        size_b: 0.05044818310776797
        thickness: 0.018212920775564686
        pose: {x: 0.06611987827892712, y: 0.06350843518194314, yaw: 1.3891298823534663}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06950214373342742
        size_b: 0.09318566408892906
        thickness: 0.013144222811971988
        pose: {x: 0.0038458003881142455, y: 0.007794140795891885, yaw: -2.1478536340656964}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06655559488310198
        size_b: 0.08995997183583171
        thickness: 0.019099546435022895
        pose: {x: 0.0680058598313325, y: -0.061034372377213986, yaw: 0.9889133501157179}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.09893956233271989
        size_b: 0.06556056649424104
        thickness: 0.018519288228506646
        pose: {x: -0.14578593987305405, y: 0.07694284201701909, yaw: 2.3466076881181728}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06842224074615383
        size_b: 0.08267313533727952
        thickness: 0.01970338667752456
        pose: {x: 0.1313645955360959, y: -0.08132930298785525, yaw: -0.26740800795103503}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04951313126576857
        size_b: 0.06917094239681855
        thickness: 0.015625205200812838
        pose: {x: 0.04194477009792953, y: -0.01581042705519533, yaw: 1.758178410146522}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08083907969744869
        size_b: 0.07605811423651061
        thickness: 0.016077075881521255
        pose: {x: 0.08231009645105983, y: 0.0969151517113597, yaw: -1.7145396147539393}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.059902797235494354
        size_b: 0.04146010289045639
        thickness: 0.011875681511652981
        pose: {x: 0.04466091529136251, y: -0.08623101663279578, yaw: 1.9433371346076127}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0519175162485114
        size_b: 0.08776883858826137
        thickness: 0.01167925406523291
        pose: {x: -0.017136735365068413, y: 0.06792734961865007, yaw: 0.3615420788555994}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08248346315448546
        size_b: 0.055340073041487525
        thickness: 0.011553986187024239
        pose: {x: -0.12405109999736974, y: -0.057102552560576045, yaw: -2.0202205425290565}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.048223250000889846
        size_b: 0.04379612592546728
        thickness: 0.01613028489783027
        pose: {x: -0.008761632452381873, y: -0.001214656406518605, yaw: 2.7091112756904083}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05519484159278444
        size_b: 0.04605733271900083
        thickness: 0.014365168959976497
        pose: {x: -0.15116160955343363, y: -0.003460569599361585, yaw: 1.8347860077223777}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08338584243680158
        size_b: 0.04081318733609911
        thickness: 0.019425549481652052
        pose: {x: 0.12272369027025301, y: 0.03753568299847437, yaw: -1.920108194255728}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06232818433606627
        size_b: 0.062247846960434255
        thickness: 0.019756961388534736
        pose: {x: -0.06792187186254672, y: 0.003974962614142374, yaw: -1.73999661035784}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06246453670009511
        size_b: 0.06749883029038016
        thickness: 0.011384090088566862
        pose: {x: 0.09321624661903138, y: -0.08171010944692977, yaw: -1.9131678537669194}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06674815904799226
        size_b: 0.07270772187258802
        thickness: 0.01914274629869686
        pose: {x: -0.13202956696242718, y: 0.03159306671541344, yaw: -0.6746771676026926}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04082580287317376
        size_b: 0.0654146978449846
        thickness: 0.010685851793160176
        pose: {x: 0.034832976202390536, y: 0.041386598024829, yaw: 1.9283713503629611}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04974616432366329
        size_b: 0.06852755636500799
        thickness: 0.013572739777006869
        pose: {x: -0.12083948891286644, y: -0.08168331519469274, yaw: -0.2379749976142458}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09724507783439447
        size_b: 0.04113368888536701
        thickness: 0.016928304176690195
        pose: {x: -0.024724641912122564, y: -0.0725901298137857, yaw: -1.9089002806085487}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06060805508211689
        size_b: 0.060369178519544625
        thickness: 0.014357326759252168
        pose: {x: 0.045494444644744496, y: 0.10877541189033997, yaw: -1.4720857804599305}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.052415843376432195
        size_b: 0.05418931250422706
        thickness: 0.01802830916870129
        pose: {x: -0.037134051488024414, y: 0.0667890932267991, yaw: -1.9482011337843472}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05346400666357372
        size_b: 0.0876771160785544
        thickness: 0.016473227917440075
        pose: {x: -0.06393544229763959, y: -0.035958603811672527, yaw: 1.3026837391580965}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06505655407444474
        size_b: 0.07119974387851297
        thickness: 0.012107903561964267
        pose: {x: 0.060152277667536946, y: 0.10675324448102486, yaw: 2.620946940835946}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04820223624331829
        size_b: 0.08278072727687066
        thickness: 0.01326794637043316
        pose: {x: -0.08817377041425202, y: 0.02356608115666506, yaw: -0.8909432139731814}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06061242355036729
        size_b: 0.07408632130216891
        thickness: 0.012603139479994568
        pose: {x: 0.12211693286653105, y: -0.08336533765436227, yaw: -0.33805165014757543}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04830852949882548
        size_b: 0.0586406574949284
        thickness: 0.01829226867869946
        pose: {x: 0.009779846700362096, y: 0.004006738481764711, yaw: 2.988164687655737}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09300656678086212
        size_b: 0.04659373035315284
        thickness: 0.010802742309379816
        pose: {x: 0.058240403637157365, y: -0.049795104771570196, yaw: -2.1131915072304546}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.042523218576204565
        size_b: 0.06588250056874088
        thickness: 0.015351192140191112
        pose: {x: -0.08962925253694792, y: 0.0966672387513477, yaw: 2.2418409248207185}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04098117706521536
        size_b: 0.06944983820478742
        thickness: 0.017121570040203992
        pose: {x: -0.15599924411274663, y: 0.08421844607287818, yaw: -0.07282550907814267}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05409356604800325
        size_b: 0.06736541495146653
        thickness: 0.0156241016277359
        pose: {x: -0.16162433382987923, y: -0.07789033685132993, yaw: 0.0072644851716789915}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.05110298112354655
        size_b: 0.06033712447929945
        thickness: 0.01609829768575719
        pose: {x: -0.02580127750013453, y: -0.0657947355979805, yaw: 1.3346760758263212}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06111845005831046
        size_b: 0.07199257959762602
        thickness: 0.015560528602628812
        pose: {x: -0.08190098704856874, y: 0.031623749559716696, yaw: -1.2706015214410424}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.04527708846726426
        size_b: 0.04445792129391756
        thickness: 0.011291910695402684
        pose: {x: -0.06320805224475028, y: 0.11578000244455516, yaw: -1.7860627850885928}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06812096425510386
        size_b: 0.04034628805402466
        thickness: 0.014345740664590179
        pose: {x: -0.14629255555414933, y: -0.06027425200787326, yaw: 1.3985600992895941}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04102970998146586
        size_b: 0.07653739157208661
        thickness: 0.011148768947970556
        pose: {x: 0.04842621112506637, y: -0.11729352388525364, yaw: 1.002041097469787}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04055636477467339
        size_b: 0.04101275489686497
        thickness: 0.01898271604131886
        pose: {x: -0.14391900273273714, y: 0.006340528681957457, yaw: -0.9659850640088079}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06350421032919236
        size_b: 0.08953708877842874
        thickness: 0.010718342946071512
        pose: {x: 0.13222767344667552, y: -0.055004945232963086, yaw: -2.9566575779314546}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040396071628536014
        size_b: 0.0662671291643082
        thickness: 0.013616808529868372
        pose: {x: 0.06173179831382719, y: -0.04314079824096545, yaw: 1.9623088743146573}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07272930315116422
        size_b: 0.04474531393724358
        thickness: 0.01033814203253027
        pose: {x: 0.09234888625251814, y: 0.02209520313680102, yaw: 2.994890197986847}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04224936040620235
        size_b: 0.04534604907753362
        thickness: 0.017397195077901988
        pose: {x: 0.12524800850145404, y: -0.015476843489614266, yaw: -2.6730293812988095}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04302638717874497
        size_b: 0.09341726178429618
        thickness: 0.014986156073083713
        pose: {x: -0.09280035417701168, y: -0.0077426057655521074, yaw: -0.09293443261146495}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0874876711933677
        size_b: 0.07953617819479711
        thickness: 0.014819852201288817
        pose: {x: -0.1344617661073559, y: 0.07728612265622303, yaw: -2.17844702701701}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05218605451904097
        size_b: 0.061469559599073784
        thickness: 0.010678598449344434
        pose: {x: -0.052123022690808755, y: -0.07901630873902711, yaw: 2.5591715382557068}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0438238935989185
        size_b: 0.04171779541008201
        thickness: 0.013346614468466262
        pose: {x: -0.012673129397560268, y: 0.08105240251655377, yaw: 3.121222314651205}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07760461764654605
        size_b: 0.05808062945733552
        thickness: 0.014917417150355664
        pose: {x: 0.08063048148779572, y: 0.09319366952406026, yaw: 0.8508910143909509}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.051960306723352674
        size_b: 0.0674288761870522
        thickness: 0.014814994089312222
        pose: {x: -0.13081415489749504, y: -0.0561207867668722, yaw: -3.076160186325954}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05412798053953063
        size_b: 0.09877767305048207
        thickness: 0.01413945163842211
        pose: {x: 0.15153281899522614, y: -0.11269323308604165, yaw: -1.2834086413326211}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0908592710515353
        size_b: 0.09661333904195633
        thickness: 0.014942068533962741
        pose: {x: 0.07518300785361356, y: -0.09063024689210171, yaw: 1.3422403027037948}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08153511059578301
        size_b: 0.07831657523508609
        thickness: 0.017632705882967895
        pose: {x: -0.06813051893212366, y: -0.09628291516211858, yaw: -0.09625381864117788}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06334357329137293
        size_b: 0.04010319904778634
        thickness: 0.017912267048611118
        pose: {x: -0.13598283326263286, y: 0.045306493822657945, yaw: -0.6572780297667467}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.0945130105088362
        size_b: 0.045825560950378534
        thickness: 0.01939901941545495
        pose: {x: -0.12950982739878378, y: -0.04310138820638222, yaw: 0.7209896024231148}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06525253103599266
        size_b: 0.04479457634287604
        thickness: 0.011738318140101905
        pose: {x: 0.06002070957405012, y: 0.10181275880959197, yaw: -2.5955044744370053}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06295031956117902
        size_b: 0.06480254527792109
        thickness: 0.017487878810177396
        pose: {x: 0.07309794118896804, y: 0.032481563585559675, yaw: -0.6888885287717517}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08925451554671174
        size_b: 0.07085001547383109
        thickness: 0.015965348555364255
        pose: {x: 0.14093719891218853, y: 0.029220346691157563, yaw: 1.9796229509487304}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.08612955548115889
        size_b: 0.09552444930133379
        thickness: 0.01979909031868296
        pose: {x: 0.04905851717552906, y: -0.06580642945222107, yaw: 1.5978921162179391}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04126987264419632
        size_b: 0.0735524936636077
        thickness: 0.01720999390257482
        pose: {x: -0.13188674514817364, y: 0.11842292469791413, yaw: -1.9078530337682482}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0865342711335233
        size_b: 0.04723207591557658
        thickness: 0.013654676938429963
        pose: {x: -0.050279608736257225, y: 0.010328382616163312, yaw: -0.6030313576514503}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.07653393078899258
        size_b: 0.08291849639457702
        thickness: 0.014509407745683212
        pose: {x: 0.005075801897745563, y: 0.0474387920643235, yaw: 0.8677991095506101}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05411790941600755
        size_b: 0.056735895579292386
        thickness: 0.012402520083695941
        pose: {x: -0.007353179975673613, y: -0.08410323834960999, yaw: -3.102863998428491}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.058030466711713635
        size_b: 0.05475503260687429
        thickness: 0.014632829965418322
        pose: {x: 0.13268353045903322, y: -0.08349148571940528, yaw: 1.2550457280759977}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07276874398526503
        size_b: 0.0647575349989245
        thickness: 0.017262187399431878
        pose: {x: 0.09361865332395833, y: -0.028832525810141507, yaw: 0.053892020912566174}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04080254451322497
        size_b: 0.09405745571519979
        thickness: 0.013133174488279198
        pose: {x: 0.03721135224484015, y: -0.08195870869808344, yaw: -1.503713762646665}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05272609916525183
        size_b: 0.06493759442848916
        thickness: 0.015237625571682237
        pose: {x: -0.10863386788071928, y: 0.09702045532901644, yaw: 0.2128485631542003}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06900784622764058
        size_b: 0.07055358148318491
        thickness: 0.019005047709202673
        pose: {x: 0.12974224450115482, y: 0.03326554231131335, yaw: 0.9623068757888067}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05011110671317145
        size_b: 0.04923397459769496
        thickness: 0.01643316375038099
        pose: {x: -0.020149170177606132, y: 0.10507635198587727, yaw: -2.5257036576492284}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09279771066898523
        size_b: 0.058042578421216164
        thickness: 0.017593980900908444
        pose: {x: -0.08683563228940769, y: 0.023229024784818253, yaw: -2.6630565632596714}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.0827972023213175
        size_b: 0.04515765926131171
        thickness: 0.01985089171073761
        pose: {x: 0.05894925881100302, y: -0.0033812586520226007, yaw: -1.2347475874547977}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09849034354284153
        size_b: 0.04196923676806871
        thickness: 0.016303198114240434
        pose: {x: -0.09856456925500849, y: -0.04351753634647977, yaw: -1.7553076961398606}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.054503776779466204
        size_b: 0.05123515818890775
        thickness: 0.016259609617309885
        pose: {x: 0.15036068369505387, y: -0.09316693284180046, yaw: 1.1125729954330579}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07115161735247201
        size_b: 0.06617393342454087
        thickness: 0.013859983125693066
        pose: {x: 0.14555444089144606, y: 0.08966919109261107, yaw: 1.5627362004305079}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05022770363882746
        size_b: 0.053002806009869945
        thickness: 0.019347233810448013
        pose: {x: 0.07212375129234491, y: -0.08748945715045056, yaw: -2.132059644234178}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09039062329115764
        size_b: 0.08635614720754017
        thickness: 0.017166921595827805
        pose: {x: -0.08857587353461663, y: 0.06985622337389806, yaw: -2.3232189741155405}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.067710658914188
        size_b: 0.05202194661124611
        thickness: 0.011508873209072039
        pose: {x: 0.13055769535166756, y: -0.015288254705984872, yaw: 2.054522042992277}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040618492826705224
        size_b: 0.06936884669482439
        thickness: 0.015944326875137926
        pose: {x: -0.05336442405860914, y: 0.0031067275869889055, yaw: 0.04088673905404816}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06420088396079562
        size_b: 0.07413209174666871
        thickness: 0.01492194691655644
        pose: {x: 0.05811464454940279, y: 0.07535184946161672, yaw: -1.790025684999177}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04890505016344933
        size_b: 0.043771147559462945
        thickness: 0.0159085790326167
        pose: {x: 0.13129521588032717, y: -0.037124086006593046, yaw: 3.0809800384636317}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07622701925117409
        size_b: 0.08487449616102337
        thickness: 0.013175475679127224
        pose: {x: 0.0464345800993113, y: 0.09773563743184863, yaw: -0.9863352808969883}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06140148624145809
        size_b: 0.07418600391414863
        thickness: 0.011490520245118718
        pose: {x: 0.14449471601180605, y: 0.06425904086536788, yaw: -0.2793757844083302}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05151692819173623
        size_b: 0.09807401410351867
        thickness: 0.010509973167268366
        pose: {x: -0.012507206199282084, y: -0.03052510068235241, yaw: 0.5987003806204374}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04346225361718276
        size_b: 0.04320504438216078
        thickness: 0.01405911682203761
        pose: {x: -0.050795577900596245, y: -0.06006775893762137, yaw: -2.7594581053793985}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04707535471451859
        size_b: 0.0716524265769149
        thickness: 0.014651115533367478
        pose: {x: 0.049554223991697205, y: -0.04339448532295817, yaw: -2.8268800113011796}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.09233567947575497
        size_b: 0.05215921697703848
        thickness: 0.01896582721009355
        pose: {x: -0.08223331070857827, y: -0.09091945191337444, yaw: 2.941627567045477}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04751912587468883
        size_b: 0.05960968142296508
        thickness: 0.017106442814014924
        pose: {x: -0.10722895564428411, y: 0.000349849892170101, yaw: -0.22533308913049277}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.07787602755032683
        size_b: 0.07796184493398739
        thickness: 0.0161253722907254
        pose: {x: -0.04862392750451991, y: 0.08073201161883145, yaw: -0.9511409997894416}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.051522532270619745
        size_b: 0.052332544637447326
        thickness: 0.015501165627277809
        pose: {x: -0.10907255419720727, y: -0.04389588905524772, yaw: 3.029863359845832}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04380214507647623
        size_b: 0.07135225637635241
        thickness: 0.013579801400094862
        pose: {x: 0.1460984047283138, y: 0.020794534580953573, yaw: 1.6008381137982237}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06409927191039654
        size_b: 0.07081264627123046
        thickness: 0.019869287750354424
        pose: {x: 0.14308632140762476, y: 0.08710819110543383, yaw: 1.4659746519076968}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047967266608057696
        size_b: 0.04769756357970788
        thickness: 0.016476989390930858
        pose: {x: -0.1381075084428753, y: 0.11671070451397657, yaw: 3.1283466277976792}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06075395531283248
        size_b: 0.05334475342526743
        thickness: 0.01924667157665024
        pose: {x: 0.14293708829766041, y: -0.07582039474985525, yaw: 0.817964265661721}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05522421505053062
        size_b: 0.05516653569282715
        thickness: 0.01339451517455899
        pose: {x: 0.04461513355249494, y: 0.09774100059526504, yaw: -1.8307978313447262}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06435871100103355
        size_b: 0.07391659493504593
        thickness: 0.016167293068243722
        pose: {x: 0.04246176183612199, y: 0.013201753245513481, yaw: 1.3982059368593651}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09051548497072778
        size_b: 0.08555737268196922
        thickness: 0.016583512557260708
        pose: {x: -0.12394022118140258, y: 0.03335286305576288, yaw: -2.6936516791624787}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.043027254980140164
        size_b: 0.04905171625754516
        thickness: 0.016833151614444687
        pose: {x: 0.07864774223120966, y: -0.06801745908514832, yaw: -1.200326305946655}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.08766977506878079
        size_b: 0.09215807483274255
        thickness: 0.01458198462621255
        pose: {x: -0.08995599328695185, y: -0.06574101825281421, yaw: -1.8821036527170083}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08833648919400898
        size_b: 0.05364404932824195
        thickness: 0.010655251927712921
        pose: {x: -0.11033750227019938, y: 0.009341931834036338, yaw: -1.5522246369699573}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0786914943333109
        size_b: 0.05809224151058478
        thickness: 0.018947169687783174
        pose: {x: 0.05755923955501229, y: 0.09135848088908154, yaw: 2.539034092990576}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07056048165055158
        size_b: 0.07218237960279697
        thickness: 0.012985951882165957
        pose: {x: -0.08046684131412155, y: 0.10488571644626989, yaw: -2.820253052092545}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06999100403320502
        size_b: 0.05983161936645921
        thickness: 0.012863814466249958
        pose: {x: -0.02833307825173357, y: 0.09873118810187798, yaw: -1.690924999741012}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09203178774549861
        size_b: 0.04321314426458534
        thickness: 0.017239227983306363
        pose: {x: 0.15558438905671182, y: 0.005392460853886271, yaw: -2.135272546638262}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06730513572663183
        size_b: 0.09125538938967902
        thickness: 0.019305752528165958
        pose: {x: -0.022285800433555825, y: 0.005495078258059588, yaw: 2.061148798257191}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07358888683182138
        size_b: 0.0460658615761246
        thickness: 0.016955362707255884
        pose: {x: 0.08204815177272681, y: -0.09582107032387971, yaw: -1.3458117884608953}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05701910591024275
        size_b: 0.08845769952576851
        thickness: 0.0136756276376503
        pose: {x: 0.05278305499167213, y: 0.002366577879230808, yaw: 0.16670352113467857}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.08440105453823961
        size_b: 0.047653994392438725
        thickness: 0.014911094941361232
        pose: {x: 0.08209355387884659, y: 0.09548221978435126, yaw: 0.05076295374612805}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.046814462147136665
        size_b: 0.07190694833726846
        thickness: 0.013007887361567633
        pose: {x: 0.03735914089309644, y: 0.0069635548227514055, yaw: 0.7609397441521297}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05384211913937949
        size_b: 0.05877510166040467
        thickness: 0.012356740486673881
        pose: {x: 0.140758432822061, y: -0.008699935450521949, yaw: 1.3183423122003726}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05243665197194186
        size_b: 0.049196739962917985
        thickness: 0.01759009022798682
        pose: {x: 0.14124256733996107, y: -0.08234391336270419, yaw: 0.6194624369122725}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0671146330039077
        size_b: 0.05619850881885581
        thickness: 0.01135826637959346
        pose: {x: -0.13738861930594523, y: -0.007110217490060855, yaw: 0.4321418339703085}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07976305045181331
        size_b: 0.04312965845836241
        thickness: 0.012754079730977115
        pose: {x: -0.02683782149442379, y: -0.00023861769754346396, yaw: 1.6644318216922347}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04655780243461525
        size_b: 0.06407935870656756
        thickness: 0.01885744596320714
        pose: {x: 0.0796579270924058, y: -0.08316256953934203, yaw: 0.42134001612492256}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05090798783840927
        size_b: 0.0962191741475599
        thickness: 0.013402614850283177
        pose: {x: -0.1362187139169257, y: 0.05293419303898353, yaw: -3.0721614459442286}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06823855513733178
        size_b: 0.09497402909194158
        thickness: 0.01625650926222767
        pose: {x: -0.023679909247309915, y: 0.08266974410940434, yaw: 1.4314944271867622}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.07863804105003445
        size_b: 0.04801872192816681
        thickness: 0.012564547850150693
        pose: {x: 0.11519143923939126, y: -0.032084161599985846, yaw: 0.19786700888359876}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09914561823439744
        size_b: 0.06690596765381278
        thickness: 0.010596462768475647
        pose: {x: -0.02834640814749767, y: -0.05477786562774753, yaw: 2.51347550517667}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06764144954583196
        size_b: 0.09161453901148148
        thickness: 0.01663896939379029
        pose: {x: -0.006719919731505097, y: 0.0779114861937365, yaw: 0.9135797428371237}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04841996929905316
        size_b: 0.09665578601654601
        thickness: 0.017591222110472846
        pose: {x: -0.1353381526904655, y: -0.06708774975199354, yaw: -2.6014764537065735}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.042393220879423286
        size_b: 0.040247756606981086
        thickness: 0.019020744711234387
        pose: {x: 0.04905700862867854, y: -0.026066404766013185, yaw: 1.2395000205994284}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08237675753106397
        size_b: 0.06991009066337273
        thickness: 0.016769733897661544
        pose: {x: 0.04001009805582499, y: 0.042499987305838635, yaw: 0.1079074276057237}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.07213803377089914
        size_b: 0.043260307166538205
        thickness: 0.016122028523368786
        pose: {x: -0.1159385148725989, y: 0.09298327156413214, yaw: 3.045207497880326}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04757363528718083
        size_b: 0.052617748702412676
        thickness: 0.019309749620349693
        pose: {x: -0.10334717470371098, y: 0.036429775713072626, yaw: -2.450171817647365}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.043381425020951284
        size_b: 0.05848283924769136
        thickness: 0.014843600461586188
        pose: {x: -0.1524968358746659, y: 0.002929094583264475, yaw: 2.5414205663320546}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.05523243583735665
        size_b: 0.0502626397675996
        thickness: 0.017415687774681887
        pose: {x: -0.03181947979018268, y: -0.058182992516201265, yaw: -0.4600643150441712}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04518080707905061
        size_b: 0.05431753035578504
        thickness: 0.010372053776336623
        pose: {x: 0.1327900871797101, y: 0.05468771973701256, yaw: 2.842676700326648}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04952879853624874
        size_b: 0.08234985064617992
        thickness: 0.011780099316403114
        pose: {x: -0.14382649102777778, y: 0.11695193183633404, yaw: -1.4175542105947143}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07534972939646042
        size_b: 0.09792116288579543
        thickness: 0.013045743991880344
        pose: {x: 0.07158231767618387, y: -0.04201481256187714, yaw: 1.610658714649892}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08082243575142141
        size_b: 0.06367979419236708
        thickness: 0.013597758672119344
        pose: {x: 0.06586266230839985, y: 0.08802942981238696, yaw: -1.2239412977861197}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07674737833860668
        size_b: 0.09241184015593397
        thickness: 0.018145338415846653
        pose: {x: -0.13164140864493457, y: -0.0022066257288776425, yaw: 0.12212137763423314}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07678923552194727
        size_b: 0.09462816810174612
        thickness: 0.01672184920387762
        pose: {x: -0.03282250558229497, y: 0.056342708404177946, yaw: 2.4126050007989885}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.047472609791394754
        size_b: 0.08217622390914806
        thickness: 0.01797617684879314
        pose: {x: -0.06322831223847843, y: 0.11288091630162311, yaw: 2.964088935672801}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.047342664048424306
        size_b: 0.04441133237480605
        thickness: 0.014242455403088295
        pose: {x: 0.1491782196356719, y: -0.04035473617010928, yaw: 2.880615065682611}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.05065545203527961
        size_b: 0.04851379404919885
        thickness: 0.01582628416007647
        pose: {x: -0.023859072307384963, y: 0.10671474066866027, yaw: 2.0942736306088374}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07593155159257703
        size_b: 0.08981173631459996
        thickness: 0.019250281114484225
        pose: {x: -0.11173497368318328, y: -0.08459366834971865, yaw: -1.0688282965046092}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.09688116984726206
        size_b: 0.0914628517635245
        thickness: 0.014713140087013032
        pose: {x: -0.044648534479274304, y: 0.018728231360526898, yaw: -2.1468859940138874}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04926558996226663
        size_b: 0.04329070561571432
        thickness: 0.010699818640300037
        pose: {x: 0.15634593970021154, y: -0.013182799251726836, yaw: 1.1949884639333481}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07899139430669774
        size_b: 0.08546571797539029
        thickness: 0.015857514095982458
        pose: {x: -0.04983819797840083, y: -0.10234427212912578, yaw: -0.07653249983708355}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06271311609645665
        size_b: 0.06854677836414945
        thickness: 0.0174252676279971
        pose: {x: 0.06155283505870622, y: 0.07543503804588636, yaw: 2.433526091238993}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.09180953018569493
        size_b: 0.06173293000816055
        thickness: 0.013946699782138156
        pose: {x: 0.0647670314380234, y: -0.006091411463537089, yaw: -2.302589542082278}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06431736390871194
        size_b: 0.06453248621255164
        thickness: 0.015382969342743472
        pose: {x: 0.11565134826686752, y: -0.09637688028726508, yaw: 0.030976162188570022}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.0740737856043342
        size_b: 0.07286393953965173
        thickness: 0.013058225421716004
        pose: {x: -0.094052942360323, y: 0.10187319423811131, yaw: 1.1032948135442462}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.06251298411028172
        size_b: 0.05151639959151998
        thickness: 0.018690338977923146
        pose: {x: 0.10077282583054897, y: -0.08816110572703573, yaw: -1.6503350705874382}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.042962427506282055
        size_b: 0.08490018296575391
        thickness: 0.018807019169478897
        pose: {x: 0.04035275852995006, y: 0.019405392333995842, yaw: 0.08119752801828195}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04968120246738547
        size_b: 0.07931388179354326
        thickness: 0.010576470665377714
        pose: {x: 0.16095980615570718, y: -0.07369123976433324, yaw: -2.500028696100639}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.055548851283398815
        size_b: 0.04286479500557173
        thickness: 0.012112740920636259
        pose: {x: 0.09847133866754262, y: 0.06302885695623014, yaw: -0.9827192553338717}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07613878690696181
        size_b: 0.07970290960235055
        thickness: 0.014287057492451917
        pose: {x: -0.04756052306031669, y: -0.016932320166502965, yaw: 0.4083396742249046}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.0507811272899336
        size_b: 0.04957689106464178
        thickness: 0.013999105335802276
        pose: {x: -0.029991688441885628, y: 0.08563294922391501, yaw: 1.095854749321025}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.041240409510905685
        size_b: 0.05146001200558724
        thickness: 0.012521827877116108
        pose: {x: 0.09526734665300578, y: 0.11048218869519065, yaw: -2.2973280597036183}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09114784074757575
        size_b: 0.0648368676594769
        thickness: 0.010836395329418907
        pose: {x: 0.03405425928141334, y: -0.08754592185977157, yaw: 1.3795683837766246}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05036168889094388
        size_b: 0.06895425185993315
        thickness: 0.016862346570733613
        pose: {x: 0.153593114781761, y: 0.06283873135426282, yaw: -0.5485803163595495}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06004336436977987
        size_b: 0.09319680624322976
        thickness: 0.011309963520580127
        pose: {x: -0.11394657747945727, y: 0.06060738859541619, yaw: 2.8070445548648486}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05293224145913878
        size_b: 0.04595850861315577
        thickness: 0.01093315246808398
        pose: {x: 0.008902697414192279, y: -0.07944375284584951, yaw: -2.071085927214443}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04264913509777513
        size_b: 0.057636706966397354
        thickness: 0.014555308890147473
        pose: {x: -0.11413834548757275, y: -0.07662188836717078, yaw: -3.1276753018784413}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.048201289665348285
        size_b: 0.05626617984015783
        thickness: 0.011270569584649339
        pose: {x: -0.05047129743017174, y: 0.028456931907435718, yaw: 1.264820898219857}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06981431303842114
        size_b: 0.08818799824781737
        thickness: 0.01255407720932119
        pose: {x: 0.1374026537269347, y: 0.06090093867354304, yaw: 1.5248241065021624}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05261731467777652
        size_b: 0.044114802403536914
        thickness: 0.01333929753330854
        pose: {x: 0.13266265657668092, y: -0.024748500277521377, yaw: -0.927810902226053}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04734567907124646
        size_b: 0.09836600075127477
        thickness: 0.016932219141578633
        pose: {x: -0.043517802134264205, y: -0.09213824235122145, yaw: -0.4356273821315986}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07322948763241999
        size_b: 0.04760671357223463
        thickness: 0.013246417082227218
        pose: {x: 0.05885599933851918, y: -0.02089103123531226, yaw: -0.13403828734744883}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.05884143094875569
        size_b: 0.06617345458867796
        thickness: 0.01670561290291165
        pose: {x: 0.04743538070122438, y: 0.09641012329665781, yaw: 2.4980429479677086}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_right
        size_a: 0.09798776157718278
        size_b: 0.04064714064618328
        thickness: 0.017726496090046784
        pose: {x: -0.004113062889693098, y: -0.08632089520324301, yaw: 1.218072360514478}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07456247839147043
        size_b: 0.05616988582340382
        thickness: 0.011545472881256288
        pose: {x: 0.11027070956952525, y: -0.08646680128669904, yaw: -1.3162441018406223}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.058983206878613526
        size_b: 0.09138055039924597
        thickness: 0.010288607434041733
        pose: {x: 0.119353856271785, y: -0.005305442614951982, yaw: -0.2694694930222248}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04553766444493852
        size_b: 0.046253977743323814
        thickness: 0.012091334537061037
        pose: {x: -0.14537204664749265, y: -0.028024569734496185, yaw: -2.7566888695159024}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.051815000209043095
        size_b: 0.06250847423389325
        thickness: 0.013525650869521968
        pose: {x: -0.13684572339734183, y: 0.04628344505237898, yaw: -2.716300588569046}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09164175170127276
        size_b: 0.05808568594069565
        thickness: 0.011667874877007788
        pose: {x: 0.10312833767127785, y: 0.09011215545981766, yaw: 2.5466567307182872}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09599611179586082
        size_b: 0.04857539199686038
        thickness: 0.014894173445631799
        pose: {x: -0.0811070089012295, y: -0.016412264103088284, yaw: 1.1772980947758818}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.06393313494420938
        size_b: 0.07802524421869136
        thickness: 0.010681270978872231
        pose: {x: -0.029142528315366317, y: -0.012394495342238715, yaw: -0.4622375009190747}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04800398674021199
        size_b: 0.06653123915319543
        thickness: 0.018241942750544533
        pose: {x: -0.04232669011678164, y: 0.08537414494668144, yaw: -0.4518744935735155}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.08200483497829464
        size_b: 0.09036607573820524
        thickness: 0.013793250268304934
        pose: {x: 0.056645063751739, y: 0.0011120065883517272, yaw: 1.7197707081401479}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09579437472902635
        size_b: 0.08719465148188493
        thickness: 0.01166299297914069
        pose: {x: -0.08567112209235188, y: 0.04781722277708068, yaw: -3.095588463475648}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06873465817929739
        size_b: 0.06871039805566749
        thickness: 0.014791707375393228
        pose: {x: 0.07305939871546904, y: 0.0871946856444793, yaw: 1.008545925176917}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06463207205525223
        size_b: 0.0988708336736867
        thickness: 0.018572259530376264
        pose: {x: 0.038512743101674574, y: -0.083008855262243, yaw: -1.521801207638337}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.052048065019484537
        size_b: 0.061571662153954314
        thickness: 0.016580777253590296
        pose: {x: 0.15405556285291996, y: -0.08501499410884507, yaw: -2.2813575167464366}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.053741482560087386
        size_b: 0.09330422217437995
        thickness: 0.015968175603693555
        pose: {x: -0.01544662695475442, y: -0.05089154596515394, yaw: -2.9021115656838647}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.044359133954959135
        size_b: 0.042443648902804276
        thickness: 0.0156521342224806
        pose: {x: -0.03710980150354448, y: 0.008884917751954519, yaw: 1.3090718449448016}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.05191299884855652
        size_b: 0.07620365712202658
        thickness: 0.01625057496412732
        pose: {x: 0.1390816960072677, y: 0.004287162893715341, yaw: 2.963398857374715}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.059511961159663423
        size_b: 0.059563817800188615
        thickness: 0.01189306543776076
        pose: {x: -0.08077242605783268, y: -0.04493036761490024, yaw: -0.8538962387930096}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.09831299974567238
        size_b: 0.09523238559253486
        thickness: 0.012866369531047115
        pose: {x: 0.08170558381521674, y: -0.028479217234874885, yaw: -1.8874174780368644}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04709407913681135
        size_b: 0.04477582290884058
        thickness: 0.018867881523493328
        pose: {x: -0.011293341815695617, y: 0.02081744458188015, yaw: -0.007629854351193899}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07748352114155521
        size_b: 0.05712489521519637
        thickness: 0.01881113880360573
        pose: {x: -0.12139993825666745, y: 0.08192351987821014, yaw: -0.7893426461025794}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.04138736435996489
        size_b: 0.047135093305384124
        thickness: 0.013428325623504395
        pose: {x: 0.143152562654883, y: 0.060876903710823715, yaw: -1.1475623574785851}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0433319138851158
        size_b: 0.06816581137900866
        thickness: 0.014127989371390155
        pose: {x: -0.07132562688224768, y: 0.09004445478777016, yaw: 0.043297219855138014}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.048524676980133394
        size_b: 0.08230458628534745
        thickness: 0.013722104060175799
        pose: {x: -0.019125538181122947, y: -0.043996559336479474, yaw: 0.5982622947231842}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04465140157632032
        size_b: 0.06995187577771639
        thickness: 0.016820057635313697
        pose: {x: -0.07817551500850152, y: 0.03671864612989656, yaw: -2.3866520236940363}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06682082224476775
        size_b: 0.07034267431269896
        thickness: 0.010129671931378752
        pose: {x: -0.10911152452617869, y: -0.01233268947309582, yaw: -0.9641652391294127}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.070514825765339
        size_b: 0.06287420975743511
        thickness: 0.018852778506662192
        pose: {x: 0.0492091065828936, y: 0.10327555711991099, yaw: 2.2355745732989423}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.049784159329095704
        size_b: 0.08314919389885708
        thickness: 0.015485209325883474
        pose: {x: 0.048353673984701195, y: 0.0910889600007988, yaw: -2.1794944040416957}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04175529431987304
        size_b: 0.05596505390739154
        thickness: 0.011255489703962979
        pose: {x: -0.15203974190930045, y: -0.10034981963349976, yaw: 2.1196448278788136}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06914361728121304
        size_b: 0.09669520197405296
        thickness: 0.01778965664655384
        pose: {x: -0.006311700725258468, y: -0.09374718662914852, yaw: -0.2500980270706119}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05460599482051656
        size_b: 0.09904834469702495
        thickness: 0.015605161989876194
        pose: {x: 0.08213546434444013, y: -0.09700340453206113, yaw: -1.9832848763112647}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07396915642181806
        size_b: 0.053925146343388845
        thickness: 0.015044527596707526
        pose: {x: -0.016581901938747225, y: 0.05183568986755624, yaw: 0.41644288414509845}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08137708815769802
        size_b: 0.09521169253903963
        thickness: 0.014284752340111031
        pose: {x: 0.10180453962445235, y: -0.014868029306332315, yaw: -1.2716026477252094}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05024864311556154
        size_b: 0.0425198308450741
        thickness: 0.010395595142098441
        pose: {x: -0.05111657267357697, y: -0.04139584959366431, yaw: 2.9943160076190445}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07749441034120705
        size_b: 0.0886138413553807
        thickness: 0.013434107296307425
        pose: {x: -0.1258057001517073, y: -0.014798455923295734, yaw: 2.6580096319409723}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04966819087008651
        size_b: 0.05082553064262789
        thickness: 0.013550184284024639
        pose: {x: -0.1333173124429406, y: 0.05998241022348547, yaw: 2.056338822730986}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: rectangle
        size_a: 0.04932838597048181
        size_b: 0.07727889472649979
        thickness: 0.014371001532514825
        pose: {x: 0.06664569292043979, y: 0.001318247461192662, yaw: 2.8006278251915857}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04193665611653324
        size_b: 0.08549210444350555
        thickness: 0.017407918441791244
        pose: {x: 0.07607206823589843, y: -0.07656182379851746, yaw: 2.888125282494289}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.040865648294384424
        size_b: 0.04895488590219183
        thickness: 0.016515901456275583
        pose: {x: 0.15118994397049254, y: -0.04008200884646029, yaw: -2.0468061566961104}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09880942025144981
        size_b: 0.0724418451791583
        thickness: 0.014607547904059742
        pose: {x: -0.021574707714814435, y: 0.032006816219729645, yaw: 2.144199171139289}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09550877777736984
        size_b: 0.07993068108439301
        thickness: 0.014519425438783873
        pose: {x: -0.040625350344319106, y: -0.052289443024676724, yaw: -1.4339492130716318}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05855578085980002
        size_b: 0.06927179399884033
        thickness: 0.012694491222594133
        pose: {x: 0.13907037106498804, y: 0.016528266808005856, yaw: -1.7652722445220266}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05121759157639447
        size_b: 0.04874143876914493
        thickness: 0.01093527647061504
        pose: {x: -0.14320072985571636, y: 0.07047772532781779, yaw: -2.265907806443776}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.056603595214014514
        size_b: 0.054934997889179736
        thickness: 0.014535824389728377
        pose: {x: 0.08442366448430351, y: 0.08954964818896341, yaw: 1.412148556981534}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.07360641679734202
        size_b: 0.06033052934489749
        thickness: 0.019349553294702976
        pose: {x: -0.1401505566286155, y: -0.019350034884262915, yaw: -0.12484155433930333}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04135327673276767
        size_b: 0.08804638260824478
        thickness: 0.0184491642999884
        pose: {x: 0.01217607616442638, y: -0.006879203290064558, yaw: -0.18292560683427306}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06315042189052579
        size_b: 0.04628255791995019
        thickness: 0.0146438135477241
        pose: {x: -0.025854142227048543, y: 0.02869104938636699, yaw: -0.11041924265163239}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.05319320567716076
        size_b: 0.049283191413189216
        thickness: 0.014701486364918519
        pose: {x: 0.10510065143371607, y: 0.08289901328321918, yaw: -2.538245554581753}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09782888216091032
        size_b: 0.052596245532281274
        thickness: 0.01867401905602737
        pose: {x: 0.15235212826030564, y: 0.0331119899007449, yaw: 1.8597062639150215}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.055787391158436596
        size_b: 0.04742904672054219
        thickness: 0.012484885114504176
        pose: {x: -0.018149860306826762, y: 0.10205658941227527, yaw: -2.330323898299006}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09349622774800102
        size_b: 0.054486110168825354
        thickness: 0.01644010728680129
        pose: {x: -0.13041245205532948, y: -0.0029000624504298134, yaw: 1.5161899528078004}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05063932696754481
        size_b: 0.08728588767995461
        thickness: 0.013237853848417958
        pose: {x: 0.09539857152970696, y: -0.06292911446491864, yaw: -0.7507187079280611}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04857889245987948
        size_b: 0.04761492543919851
        thickness: 0.013974673769275015
        pose: {x: 0.0967384220309189, y: 0.030250555693491582, yaw: -1.1586269564446297}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04408981000914827
        size_b: 0.050710489550696736
        thickness: 0.012671711273339943
        pose: {x: 0.020628652954279403, y: -0.052874711706530506, yaw: -3.0316126047223153}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.04086429900802087
        size_b: 0.09717565783767348
        thickness: 0.013185967952155523
        pose: {x: -0.1070954577679942, y: 0.042693566717600134, yaw: 0.33086827651135975}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.08868444268879289
        size_b: 0.040008375085953306
        thickness: 0.01761188550179518
        pose: {x: -0.04309133530475637, y: 0.01647178705168517, yaw: -2.4374710695841197}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06389769796727572
        size_b: 0.07639251530776078
        thickness: 0.015236963330916318
        pose: {x: 0.05116366978642137, y: -0.0012629453791016543, yaw: 2.4976303910190802}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04561200529810875
        size_b: 0.06700922211938001
        thickness: 0.01914416378128032
        pose: {x: -0.004999670957207936, y: -0.05207235142492611, yaw: 1.1215255514718194}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08998284419904926
        size_b: 0.05226183800165208
        thickness: 0.014538760891280979
        pose: {x: -0.046089319260493325, y: 0.09362267065277768, yaw: 0.31428207551688647}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07271460540803176
        size_b: 0.04441099061305084
        thickness: 0.016089125011697798
        pose: {x: -0.08236672900421575, y: -0.07413770096859591, yaw: -2.163275665821596}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.054174023073144825
        size_b: 0.0877992391138161
        thickness: 0.011237341702295227
        pose: {x: 0.128130268075578, y: -0.09073977339782051, yaw: -0.3210555013480443}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09450344263440852
        size_b: 0.0558753415144396
        thickness: 0.018974715597642414
        pose: {x: 0.0662931353571778, y: 0.09440333643554946, yaw: -1.8343517619984069}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08361668395150045
        size_b: 0.08007206222827137
        thickness: 0.018700086779797107
        pose: {x: 0.13557976204347094, y: 0.011808856898640717, yaw: -0.8720060999687838}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05690626563115814
        size_b: 0.06835952802267511
        thickness: 0.01805321509777768
        pose: {x: 0.1345786380617748, y: -0.0958056990675463, yaw: -1.1657858696875325}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05172279132584023
        size_b: 0.04456200885149457
        thickness: 0.017801403402965595
        pose: {x: -0.0012141447741080558, y: -0.08761514402111432, yaw: 3.0634079251105124}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07307356922946467
        size_b: 0.09962578948689818
        thickness: 0.011091423472342096
        pose: {x: 0.0774722871877036, y: -0.09736786872245824, yaw: 1.5325699848990908}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.08709445933288879
        size_b: 0.0814052963299278
        thickness: 0.017142792320612138
        pose: {x: -0.07188076637122413, y: 0.026144014731062204, yaw: 0.07407391380941686}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.04154840922776956
        size_b: 0.09870606992044906
        thickness: 0.019576266163421674
        pose: {x: 0.006656411267268241, y: -0.013510239319862123, yaw: -2.9984743083922027}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05478938855865463
        size_b: 0.098548438404863
        thickness: 0.013858873096722986
        pose: {x: 0.021023413257526824, y: 0.07256018302204853, yaw: -1.6956179925728172}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05398994966795693
        size_b: 0.07129331266674732
        thickness: 0.018243148289073856
        pose: {x: -0.08672428944678247, y: -0.06974130361942191, yaw: 2.7485527457794188}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04950044858930386
        size_b: 0.06900053197779665
        thickness: 0.011447431975269805
        pose: {x: 0.13426417604458787, y: 0.06931558714345498, yaw: -0.5931816942157222}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05455640209820911
        size_b: 0.062422798612194186
        thickness: 0.014864702608829118
        pose: {x: -0.08190445798372864, y: 0.10161594659049371, yaw: -1.061725147465912}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.042705849007042704
        size_b: 0.07907778819143924
        thickness: 0.01446159988510417
        pose: {x: 0.08764951304765697, y: 0.013786789429768576, yaw: 3.00182247949956}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07736507294552933
        size_b: 0.09979507136121551
        thickness: 0.013394312311800308
        pose: {x: 0.09242478432510177, y: 0.09796176779254737, yaw: 2.9360517239695936}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.0714961377590708
        size_b: 0.05247308890999692
        thickness: 0.01341089622051073
        pose: {x: 0.02865063258410975, y: 0.08183134163318817, yaw: 0.9627587811727825}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05036288178377235
        size_b: 0.0720041724133525
        thickness: 0.01396329853686753
        pose: {x: -0.06596949306402539, y: -0.10965260265774031, yaw: -2.3601525237508656}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.046547789080878504
        size_b: 0.0545052889245831
        thickness: 0.011345424375311572
        pose: {x: -0.13328118171033185, y: 0.09649551166424289, yaw: -2.7064061861152315}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05895479144228875
        size_b: 0.04231962169357565
        thickness: 0.012026868019061745
        pose: {x: 0.12037648150200818, y: -0.03918064153492658, yaw: 1.4758786415357417}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06304778785356478
        size_b: 0.0636628530536018
        thickness: 0.01571937718182983
        pose: {x: 0.03489839476879392, y: -0.04317694975811341, yaw: 3.1319245828224194}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06616084908561527
        size_b: 0.08505112131879614
        thickness: 0.01864025264602541
        pose: {x: -0.10898474879786035, y: -0.038926263723582155, yaw: -1.003785990571921}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04302427372824592
        size_b: 0.07196119277687898
        thickness: 0.013555634941249466
        pose: {x: -0.12217173202435636, y: -0.09959140983960535, yaw: -1.534323864005958}
        target: true
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.049089438610707664
        size_b: 0.06379868792919854
        thickness: 0.013858765243325494
        pose: {x: -0.14390030307607043, y: -0.057629595916560084, yaw: -0.8098259371552539}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.05982220659836721
        size_b: 0.08269589640378483
        thickness: 0.013491894783659733
        pose: {x: -0.11409460585925263, y: 0.022802075978826608, yaw: 0.18235388468782432}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04927833644206704
        size_b: 0.04864466268462205
        thickness: 0.01238785241941793
        pose: {x: -0.06257839887624521, y: -0.044629768430970676, yaw: 2.58597077836426}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.08286608200391105
        size_b: 0.0671514150042225
        thickness: 0.01462658222366552
        pose: {x: 0.12363985739107537, y: -0.0564622540140233, yaw: 1.6899811734777739}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.040861037084741265
        size_b: 0.08787918428421035
        thickness: 0.010809517092615356
        pose: {x: -0.05488371141127059, y: 0.059344741763184605, yaw: -0.025637529351356214}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.08270137687169138
        size_b: 0.04412360850380963
        thickness: 0.019778179473078004
        pose: {x: 0.028812010509821687, y: 0.050490590715946485, yaw: -2.5539038658182935}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0678054609542004
        size_b: 0.04554604015220892
        thickness: 0.010271269224362537
        pose: {x: -0.11796277871931596, y: 0.11102617631253554, yaw: 1.1036829623269506}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09198975214400709
        size_b: 0.08982132044359079
        thickness: 0.012196998982280152
        pose: {x: 0.009119868314186347, y: -0.052220120701666345, yaw: 1.997721536542664}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04153943581885784
        size_b: 0.09901778381478082
        thickness: 0.012948411505361338
        pose: {x: 0.11237248581469209, y: 0.033754305108537636, yaw: 2.916674697546637}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.04787342002424133
        size_b: 0.047718028196852905
        thickness: 0.010565898260453784
        pose: {x: 0.1496575252852814, y: 0.016187543558091665, yaw: -1.7701415548703843}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.09145630158234308
        size_b: 0.09438992724700973
        thickness: 0.0182145758800178
        pose: {x: -0.12457805125448622, y: -0.01891037317769627, yaw: -2.840636810065941}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06538150032781434
        size_b: 0.09616394242639151
        thickness: 0.018962124842657663
        pose: {x: -0.050827561084765265, y: 0.0738231436266182, yaw: 2.5760930131763153}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06697526613952853
        size_b: 0.04669949929286826
        thickness: 0.012031284994907245
        pose: {x: 0.06503121746657065, y: -0.05574908739732215, yaw: 0.8267792865183008}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.07116836960411467
        size_b: 0.05166228572879259
        thickness: 0.01070421892514642
        pose: {x: -0.03353831148887951, y: -0.02086453340577596, yaw: -2.1789013934620214}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.062237526696990425
        size_b: 0.04033567642871829
        thickness: 0.014659622885760278
        pose: {x: 0.08426047780533846, y: 0.11959232330680128, yaw: -0.7498650671749147}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09005085066260973
        size_b: 0.040955877167732344
        thickness: 0.014477236307821571
        pose: {x: 0.07039366184670068, y: 0.045666907508756155, yaw: 3.038246645786196}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0529968122793293
        size_b: 0.07895133640593324
        thickness: 0.016993609982954266
        pose: {x: 0.02014671962719189, y: -0.05681868226171995, yaw: -0.20665059863693713}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05837519253098064
        size_b: 0.04895960419283666
        thickness: 0.011356291582190517
        pose: {x: -0.15211599805960271, y: 0.09001320069421914, yaw: -1.6968456631630515}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.047519738135878065
        size_b: 0.0674957676660082
        thickness: 0.019953572414163442
        pose: {x: 0.15111542242408144, y: -0.10738272508389711, yaw: -0.07399708580085385}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.050373050095500714
        size_b: 0.09039984156596621
        thickness: 0.01667008388973773
        pose: {x: -0.02188107713911555, y: 0.014460979632463594, yaw: -0.3365539907993562}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.07242970442166738
        size_b: 0.05086665540606057
        thickness: 0.011949834848460506
        pose: {x: 0.08869004100653596, y: -0.09747421824698466, yaw: -2.8097489473803665}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07615987624698713
        size_b: 0.09227208132371673
        thickness: 0.013636644807823558
        pose: {x: -0.12311614724489423, y: -0.08527875797746351, yaw: -2.8597275450484503}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.086885653167559
        size_b: 0.07829998045042993
        thickness: 0.01124946111686132
        pose: {x: 0.09215746880100915, y: 0.01023084993512672, yaw: 1.22412552385524}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06061838897581058
        size_b: 0.05076622697571734
        thickness: 0.015610221939875019
        pose: {x: -0.11786014016514837, y: 0.07555720294535785, yaw: -2.363417346259976}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.045283303429749205
        size_b: 0.060099583449802915
        thickness: 0.010869613521360871
        pose: {x: -0.0184940720790348, y: 0.09224762783500581, yaw: -2.9272901854946327}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05113909881415121
        size_b: 0.09070799179587655
        thickness: 0.01791079884303094
        pose: {x: -0.05818087253432432, y: -0.09446091612061146, yaw: -1.3411066316621987}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.0467566456268507
        size_b: 0.06585317135804132
        thickness: 0.011016471828356673
        pose: {x: 0.07924958004672536, y: 0.07733330046210232, yaw: 0.02458538832566992}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.06483275851598248
        size_b: 0.043541820195808316
        thickness: 0.014891994842023791
        pose: {x: 0.10524103128635452, y: -0.09146632922564321, yaw: -2.0856817057091637}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.04771679661381963
        size_b: 0.04385589873816004
        thickness: 0.01765478163802304
        pose: {x: -0.11129259743759017, y: -0.07547251289091832, yaw: 1.179941883858885}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07243366580745568
        size_b: 0.09526390871897589
        thickness: 0.016707933885224253
        pose: {x: 0.054058298268033586, y: 0.0829511772773476, yaw: 2.0480606841217392}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.05060875591962225
        size_b: 0.050681079656229
        thickness: 0.010550356823320362
        pose: {x: 0.15389533594390525, y: 0.03107495192359921, yaw: 2.3867761724268313}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06972004443311468
        size_b: 0.07256809312058218
        thickness: 0.0192935377578447
        pose: {x: -0.025375880285028574, y: 0.013575543951785785, yaw: -2.587610947356543}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.0678772718135044
        size_b: 0.07555021952654893
        thickness: 0.01437010259042271
        pose: {x: -0.11890326315820426, y: -0.007926804542564364, yaw: 1.68301407543649}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.07169549790856772
        size_b: 0.050268636346098725
        thickness: 0.012451307515894117
        pose: {x: 0.038987146644309245, y: -0.07753181780276663, yaw: 2.4160892175252737}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.054844747421588035
        size_b: 0.09984643627612833
        thickness: 0.016876956538933837
        pose: {x: -0.03912690272743209, y: 0.09040568980066135, yaw: 1.6305836625647068}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.06494301415132764
        size_b: 0.052448128206552126
        thickness: 0.011797126610286845
        pose: {x: 0.11559330021184774, y: 0.09627493835632422, yaw: 2.6832128565479856}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: disc
        size_a: 0.05214919812568053
        size_b: 0.09117963168224762
        thickness: 0.016212521374104918
        pose: {x: -0.03415670799132721, y: -0.08986476353041456, yaw: 3.1312141549578048}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.05377003069920591
        size_b: 0.08229219438101582
        thickness: 0.017797498793097322
        pose: {x: 0.13264168260624462, y: -0.09361019681304764, yaw: 0.7520558373250794}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.05952106039351861
        size_b: 0.07590785290533633
        thickness: 0.010281863043299309
        pose: {x: 0.004260559412720681, y: 0.09149634101815976, yaw: 2.461018721764959}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08072535085168445
        size_b: 0.044758899474212036
        thickness: 0.014058750508295435
        pose: {x: -0.11674256003138034, y: -0.07100819025541316, yaw: -0.8398664044469974}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.09945340743665859
        size_b: 0.0971737465758461
        thickness: 0.014979509081311087
        pose: {x: -0.09724984208114766, y: 0.03883162471817548, yaw: 1.395375021867352}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.06905655607684777
        size_b: 0.04333399890277067
        thickness: 0.01140720903002651
        pose: {x: -0.00012446611498787008, y: -3.3240147513824425e-05, yaw: -1.2779598268039805}
        target: true
        density: 700.0
      - shape: triangle_right
        size_a: 0.061616766048059206
        size_b: 0.0830596348321628
        thickness: 0.010070407708687605
        pose: {x: 0.0701186437709371, y: 0.043954729648292945, yaw: 0.8480405304751781}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.04516065339819596
        size_b: 0.07445608844340426
        thickness: 0.010028266199075821
        pose: {x: 0.08962688357666743, y: 0.11728158186450138, yaw: -1.9417004619348943}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04089135989472179
        size_b: 0.06800432060988135
        thickness: 0.019090999041949434
        pose: {x: 0.11619502043317124, y: 0.007864293722093173, yaw: -1.6281261185208251}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_isosceles
        size_a: 0.08885136790862075
        size_b: 0.041408004137857946
        thickness: 0.012541537328411526
        pose: {x: -0.14524007438151418, y: 0.08533035811874783, yaw: 1.545795768818497}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07807061754122992
        size_b: 0.0407862469218243
        thickness: 0.01959117696478311
        pose: {x: -0.1347563101868294, y: -0.014856157037994672, yaw: 0.731227335232012}
        target: true
        density: 700.0
      - shape: disc
        size_a: 0.06241129492942018
        size_b: 0.09993550740877993
        thickness: 0.011834538352825958
        pose: {x: -0.0198021660517387, y: -0.01672474914619007, yaw: 0.3218000037735047}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.07581780801612575
        size_b: 0.09405539947979594
        thickness: 0.019921399364736803
        pose: {x: 0.1486267811638578, y: -0.07780392925290767, yaw: 1.5980113711231585}
        target: false
        density: 700.0
      - shape: rectangle
        size_a: 0.06156399978677534
        size_b: 0.05494378415257815
        thickness: 0.017077857105538205
        pose: {x: 0.07562727923574739, y: 0.025547400574848167, yaw: -3.1160572921758307}
        target: true
        density: 700.0
      - shape: rectangle
        size_a: 0.08953858974911405
        size_b: 0.048027353526303454
        thickness: 0.013441648877308348
        pose: {x: 0.037023880884333504, y: -0.06771108791150202, yaw: 0.3955885091572888}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.04060702446074436
        size_b: 0.04079610199873762
        thickness: 0.011346185752738876
        pose: {x: 0.08266448736415372, y: 0.1031203333928182, yaw: -0.17619053738384416}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04001336615144903
        size_b: 0.0600002184624554
        thickness: 0.010795039974470955
        pose: {x: 0.1573469329971151, y: 0.012505029520370034, yaw: 1.1475614464377388}
        target: false
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.06996074166879665
        size_b: 0.07915752853997982
        thickness: 0.013166527384192453
        pose: {x: 0.012915875409211571, y: 0.0947423530844099, yaw: 2.7284586820920307}
        target: false
        density: 700.0
  - table: {size_x: 0.4, size_y: 0.32, graspable_edges: [x_max, y_max]}
    objects:
      - shape: triangle_equilateral
        size_a: 0.07453697851979973
        size_b: 0.04793999617940934
        thickness: 0.015552928723578496
        pose: {x: -0.0769105542020939, y: 0.07612500653642776, yaw: -2.8955899241987613}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.08140775381255685
        size_b: 0.06847267082872185
        thickness: 0.013571958839336092
        pose: {x: -0.006806727983804696, y: -0.07400843144438476, yaw: -0.10370238905979834}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04508944126808846
        size_b: 0.044691689763964905
        thickness: 0.015145126699630921
        pose: {x: 0.14717997555751924, y: 0.08780586728093712, yaw: 2.563142160478396}
        target: false
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.06664506499955222
        size_b: 0.08414640634762949
        thickness: 0.015711102391713205
        pose: {x: 0.012644611817394236, y: 0.01981529482232755, yaw: 2.151763548215923}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.04526948396383843
        size_b: 0.0986962389739563
        thickness: 0.010316950402974787
        pose: {x: -0.12626748977483268, y: -0.07172359453951292, yaw: 1.229973596842676}
        target: true
        density: 700.0
      - shape: triangle_isosceles
        size_a: 0.053274308136310504
        size_b: 0.060556429421041225
        thickness: 0.010426908591061558
        pose: {x: -0.1309954206122321, y: -0.011081964408535788, yaw: 1.0543173428779804}
        target: false
        density: 700.0
      - shape: triangle_right
        size_a: 0.09272025915030947
        size_b: 0.08026038863490421
        thickness: 0.010505849113259252
        pose: {x: 0.10794840620030981, y: 0.018912844020797282, yaw: -2.102992053902588}
        target: false
        density: 700.0
      - shape: disc
        size_a: 0.04910375053361249
        size_b: 0.04232190502901293
        thickness: 0.01761447925043089
        pose: {x: -0.07499112665276508, y: -0.04120155508519062, yaw: -1.954074547910353}
        target: true
        density: 700.0
      - shape: triangle_equilateral
        size_a: 0.05901650190868575
        size_b: 0.08231329292870274
        thickness: 0.019859894188885313
        pose: {x: 0.01013026290513187, y: 0.10231344748714147, yaw: -1.350746420474103}
        target: false
        density: 700.0
