# Step 5: S_f and S_h per estimator configuration, tuned by Nelder-Mead on the log10 of
# the diagonals, minimising the mean squared q error (mm, mm, deg) against the camera
# on the most active window of the calibration bag.
calibration_step:
  step: 5
  name: noise
  date: '2026-12-25T00:49:07+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: 9d889664fa2ee1ad442739dbef32fa22206ab896c5882167b9c17a2525f55432
  bag_duration_s: 39.9999
  start_file: paper_appendix.yaml
  settings:
    rk45_max_substeps: 512
    tuning_window: 10.0
    tuning_max_steps: 80000
    tuning_max_evals: 60
    tuning_min_evals: 10
    tuning_time_budget: 25.0
    configurations: [EKF2_fwe_400Hz, EKF2_fwe_1000Hz, EKF2_fwe_3200Hz, EKF2_fwe_25600Hz,
      EKF2_rk4_400Hz, EKF2_rk4_1000Hz, EKF2_rk4_3200Hz, EKF2_rk4_25600Hz, EKF2_rk45_400Hz,
      EKF2_rk45_1000Hz, EKF2_rk45_3200Hz, EKF2_rk45_25600Hz, EKF3_fwe_400Hz, EKF3_fwe_1000Hz,
      EKF3_fwe_3200Hz, EKF3_fwe_25600Hz, EKF3_rk4_400Hz, EKF3_rk4_1000Hz, EKF3_rk4_3200Hz,
      EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz, EKF3_rk45_25600Hz,
      EKF3_rosenbrock_400Hz, EKF3_rosenbrock_1000Hz, EKF3_rosenbrock_3200Hz, EKF3_rosenbrock_25600Hz]
  upstream: {length_map: 988d8f8a45f6f6bcc439d96d87403d25d7bf914900711f5e753ed234f4fc4a9a,
    reduced: ea43e6028b6d58e595e8d84aa455c36432b456244a1aa45a7be3cbd6b8e136ec}
  seconds: 289.81
  result:
    noise_file: noise_tuning.yaml
    tuning_windows_s:
      400Hz: [5.5009, 15.4999]
      1000Hz: [5.5009, 15.4999]
      3200Hz: [5.5009, 15.4999]
      25600Hz: [12.5009, 15.6249]
    configurations:
    - model: EKF2
      integrator: fwe
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
      S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.166621517952922, q_y_mm: 3.9415496661261358, alpha_deg: 11.314020278130535}
      recoveries: 50
      evaluations: 5
      seconds: 0.2
      message: 'diverges in the first 0.25 s with every start value tried (50 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF2
      integrator: fwe
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
      S_h: [2.7746108196363786e-09, 2.7746108196363786e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 8.364164827559886, q_y_mm: 1.0259993417429631, alpha_deg: 4.574153566075792}
      recoveries: 54
      evaluations: 5
      seconds: 0.2
      message: 'diverges in the first 0.25 s with every start value tried (54 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF2
      integrator: fwe
      update_rate: 3200.0
      status: ok
      S_f: [2.2260376919321293e-10, 2.2706095189888712e-08, 0.0011505661386484256,
        162.5599704885534]
      S_h: [2.7102983187068718e-08, 4.6010789846215234e-09]
      cost: 0.24358832593617363
      cost_start: 0.5189414955276218
      rms_error: {q_x_mm: 0.416171045157624, q_y_mm: 0.05747845544766008, alpha_deg: 0.25901006595871107}
      recoveries: 0
      evaluations: 61
      seconds: 4.1
      message: ''
    - model: EKF2
      integrator: fwe
      update_rate: 25600.0
      status: ok
      S_f: [4.055302743141564e-10, 9.65124483077274e-08, 0.0022721839174007358, 45.91402728830001]
      S_h: [7.019664458138744e-08, 4.170364895133022e-07]
      cost: 0.3320398725492418
      cost_start: 0.4654846696320843
      rms_error: {q_x_mm: 0.48554484193567987, q_y_mm: 0.0518063063860479, alpha_deg: 0.3059447427845956}
      recoveries: 0
      evaluations: 61
      seconds: 10.1
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 400.0
      status: ok
      S_f: [3.803474842875097e-10, 1.1487632136129842e-08, 0.0009947511737538118,
        177.9014165077357]
      S_h: [4.712769234340788e-09, 8.609042181269782e-10]
      cost: 0.24410458334421684
      cost_start: 0.4394281096581366
      rms_error: {q_x_mm: 0.4208749058139746, q_y_mm: 0.05666756668767131, alpha_deg: 0.25250283936224005}
      recoveries: 0
      evaluations: 61
      seconds: 1.4
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 1000.0
      status: ok
      S_f: [7.288230064130611e-10, 1.2237233617880539e-08, 0.0015362721616061195,
        241.52848443590693]
      S_h: [1.1469540148361442e-08, 1.984462670140255e-09]
      cost: 0.24306649509358808
      cost_start: 0.24453893893467843
      rms_error: {q_x_mm: 0.4199428623091645, q_y_mm: 0.05692896438934225, alpha_deg: 0.25193963662498836}
      recoveries: 0
      evaluations: 61
      seconds: 3.4
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 3200.0
      status: ok
      S_f: [2.452769835249912e-07, 3.377856196761055e-08, 0.0024037937529078966, 337.3290240564042]
      S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
      cost: 0.24020494153510663
      cost_start: 0.24321006769539305
      rms_error: {q_x_mm: 0.4153991185657527, q_y_mm: 0.05695972637767511, alpha_deg: 0.25377963551255006}
      recoveries: 0
      evaluations: 61
      seconds: 9.5
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 25600.0
      status: ok
      S_f: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908, 167.49637386705757]
      S_h: [6.231173567134035e-08, 2.3054717359647914e-07]
      cost: 0.16551545912400806
      cost_start: 0.4515294119974447
      rms_error: {q_x_mm: 0.28596902103323907, q_y_mm: 0.06049086052153914, alpha_deg: 0.2829806246488664}
      recoveries: 0
      evaluations: 61
      seconds: 23.9
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 400.0
      status: ok
      S_f: [3.803474842875097e-10, 1.1487632136129842e-08, 0.0009947511737538118,
        177.9014165077357]
      S_h: [4.712769234340788e-09, 8.609042181269782e-10]
      cost: 0.24402167591434856
      cost_start: 0.43851085243611826
      rms_error: {q_x_mm: 0.42076751156188735, q_y_mm: 0.05666541927546299, alpha_deg: 0.2525181327879278}
      recoveries: 0
      evaluations: 61
      seconds: 8.3
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 1000.0
      status: ok
      S_f: [7.288230064130611e-10, 1.2237233617880539e-08, 0.0015362721616061195,
        241.52848443590693]
      S_h: [1.1469540148361442e-08, 1.984462670140255e-09]
      cost: 0.24306547560458086
      cost_start: 0.2445382510554868
      rms_error: {q_x_mm: 0.41994139703964456, q_y_mm: 0.05692893784417811, alpha_deg: 0.2519400617069587}
      recoveries: 0
      evaluations: 61
      seconds: 10.9
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 3200.0
      status: ok
      S_f: [2.452769835249912e-07, 3.377856196761055e-08, 0.0024037937529078966, 337.3290240564042]
      S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
      cost: 0.24020493348904942
      cost_start: 0.24321006186875455
      rms_error: {q_x_mm: 0.4153991067216045, q_y_mm: 0.05695972612635662, alpha_deg: 0.25377963910359885}
      recoveries: 0
      evaluations: 61
      seconds: 16.5
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 25600.0
      status: ok
      S_f: [8.242907551445875e-06, 3.1916105017032573e-07, 0.0028949049990579807,
        153.5558670043055]
      S_h: [4.887696166845684e-08, 3.3015599926162574e-07]
      cost: 0.17163648722444663
      cost_start: 0.4515294119874647
      rms_error: {q_x_mm: 0.29369505842608146, q_y_mm: 0.0600858283573036, alpha_deg: 0.285953480676777}
      recoveries: 0
      evaluations: 48
      seconds: 25.3
      message: ''
    - model: EKF3
      integrator: fwe
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.01315783835613, q_y_mm: 3.911128695257513, alpha_deg: 12.322689253364452}
      recoveries: 100
      evaluations: 5
      seconds: 0.1
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [2.7746108196363786e-09, 2.7746108196363786e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.324255082369625, q_y_mm: 3.995960131554252, alpha_deg: 11.433401704205933}
      recoveries: 250
      evaluations: 5
      seconds: 0.3
      message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 3200.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [8.878754622836418e-09, 8.878754622836418e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.350821339696605, q_y_mm: 4.0130128231987525, alpha_deg: 11.681716092787791}
      recoveries: 800
      evaluations: 5
      seconds: 0.7
      message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
        in 800 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 25600.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [7.103003698269137e-08, 7.103003698269137e-08]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 2.904078618904131, q_y_mm: 1.4530712934148307, alpha_deg: 9.40087798122127}
      recoveries: 6400
      evaluations: 5
      seconds: 8.0
      message: 'diverges in the first 0.25 s with every start value tried (6400 recoveries
        in 6400 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.01315783835613, q_y_mm: 3.911128695257513, alpha_deg: 12.322689253364452}
      recoveries: 100
      evaluations: 5
      seconds: 0.1
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [2.7746108196363786e-09, 2.7746108196363786e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.324255082369625, q_y_mm: 3.995960131554252, alpha_deg: 11.433401704205933}
      recoveries: 250
      evaluations: 5
      seconds: 0.3
      message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 3200.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [8.878754622836418e-09, 8.878754622836418e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 22.350821339696605, q_y_mm: 4.0130128231987525, alpha_deg: 11.681716092787791}
      recoveries: 800
      evaluations: 5
      seconds: 0.8
      message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
        in 800 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 25600.0
      status: ok
      S_f: [2.4670581952204432e-11, 2.7161226702868683e-09, 1.2900267874887302e-09,
        0.0001872705227964189, 0.03602868555717656, 0.1305712082494908]
      S_h: [2.9796118823222645e-05, 1.4694910861387782e-10]
      cost: 1.4291001824302136
      cost_start: 2.157848371964957
      rms_error: {q_x_mm: 1.0937338170880677, q_y_mm: 0.1327622287602537, alpha_deg: 0.46391886187434644}
      recoveries: 0
      evaluations: 61
      seconds: 18.0
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 400.0
      status: ok
      S_f: [1.799712972361304e-10, 3.7459555706648395e-09, 3.3027455955488096e-08,
        0.0374595557066484, 0.00536800142031189, 0.15796563661481822]
      S_h: [6.11521835822342e-09, 3.380024931668281e-09]
      cost: 0.5414930475477964
      cost_start: 2.4218101681148982
      rms_error: {q_x_mm: 0.6456692944198493, q_y_mm: 0.08143113573490851, alpha_deg: 0.3434722403981045}
      recoveries: 0
      evaluations: 36
      seconds: 25.6
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 1000.0
      status: ok
      S_f: [3.340088195502164e-10, 6.952120796260713e-09, 1.4535494447796534e-08,
        0.028536358973010566, 0.009962476490847404, 0.11097938391616756]
      S_h: [2.8373091938684488e-08, 5.152478193221716e-09]
      cost: 0.45541828119391264
      cost_start: 0.5462731326544027
      rms_error: {q_x_mm: 0.5960649908013378, q_y_mm: 0.08879557140626149, alpha_deg: 0.3037106426083045}
      recoveries: 0
      evaluations: 26
      seconds: 25.1
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 3200.0
      status: ok
      S_f: [3.340088195502164e-10, 2.1984536284807257e-08, 1.4535494447796534e-08,
        0.028536358973010566, 0.009962476490847404, 0.11097938391616756]
      S_h: [9.079389420379042e-08, 1.6487930218309503e-08]
      cost: 0.4397377884687742
      cost_start: 0.45610290053530766
      rms_error: {q_x_mm: 0.592085003357892, q_y_mm: 0.08526947248365983, alpha_deg: 0.28618569903092217}
      recoveries: 0
      evaluations: 20
      seconds: 26.1
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 25600.0
      status: ok
      S_f: [3.0041182247770733e-10, 8.850365032004553e-08, 3.930728954550177e-09,
        0.009063307535680444, 0.028266328848542202, 0.07122447257280015]
      S_h: [8.438517484284866e-06, 3.460495523421231e-08]
      cost: 1.4317001157013873
      cost_start: 1.6196769968400793
      rms_error: {q_x_mm: 1.0993092961237403, q_y_mm: 0.13196880399538097, alpha_deg: 0.4536556204097361}
      recoveries: 0
      evaluations: 32
      seconds: 25.5
      message: ''
    - model: EKF3
      integrator: rosenbrock
      update_rate: 400.0
      status: ok
      S_f: [4.030725096856147e-11, 8.355703232205537e-10, 3.763421301664865e-09, 0.004486863169071053,
        0.0022001708691929255, 2.421482172063264]
      S_h: [8.280667388807903e-10, 1.6215228604731974e-10]
      cost: 0.45260496768515857
      cost_start: 0.7521745123640433
      rms_error: {q_x_mm: 0.5847494924253641, q_y_mm: 0.09797214576487542, alpha_deg: 0.31792209336198013}
      recoveries: 0
      evaluations: 61
      seconds: 1.9
      message: ''
    - model: EKF3
      integrator: rosenbrock
      update_rate: 1000.0
      status: ok
      S_f: [3.532725525953111e-11, 2.1654216597535557e-08, 2.8077618397386438e-09,
        0.006282936566717715, 0.0026351740094569622, 0.744154640138617]
      S_h: [1.750814922582018e-09, 3.3053330201800033e-10]
      cost: 0.4181032739917475
      cost_start: 0.4539612460291439
      rms_error: {q_x_mm: 0.5720221497146334, q_y_mm: 0.08797782041597246, alpha_deg: 0.2883640708244562}
      recoveries: 0
      evaluations: 61
      seconds: 4.2
      message: ''
    - model: EKF3
      integrator: rosenbrock
      update_rate: 3200.0
      status: ok
      S_f: [5.552313909912638e-11, 2.264557560088404e-08, 3.074111044136534e-09, 0.005725284250894974,
        0.0015108033135601672, 0.6464835867483967]
      S_h: [6.456364198705407e-09, 9.526545468301136e-10]
      cost: 0.4132370240227027
      cost_start: 0.41634914381420196
      rms_error: {q_x_mm: 0.56644423167965, q_y_mm: 0.0906554875029426, alpha_deg: 0.2901026352950926}
      recoveries: 0
      evaluations: 61
      seconds: 13.2
      message: ''
    - model: EKF3
      integrator: rosenbrock
      update_rate: 25600.0
      status: ok
      S_f: [4.593581828251515e-11, 4.186275424355985e-08, 4.253697580197435e-09, 0.0016332188370809183,
        0.001298064644584104, 0.5714408802294139]
      S_h: [5.595628325867731e-07, 2.0100990982006733e-09]
      cost: 1.4323515488558598
      cost_start: 1.6081692259185192
      rms_error: {q_x_mm: 1.09515552996407, q_y_mm: 0.13324460368443664, alpha_deg: 0.4639308026354297}
      recoveries: 0
      evaluations: 48
      seconds: 25.1
      message: ''
  fit:
    diverged: [EKF2_fwe_400Hz, EKF2_fwe_1000Hz, EKF3_fwe_400Hz, EKF3_fwe_1000Hz, EKF3_fwe_3200Hz,
      EKF3_fwe_25600Hz, EKF3_rk4_400Hz, EKF3_rk4_1000Hz, EKF3_rk4_3200Hz]
    ok: [EKF2_fwe_3200Hz, EKF2_fwe_25600Hz, EKF2_rk4_400Hz, EKF2_rk4_1000Hz, EKF2_rk4_3200Hz,
      EKF2_rk4_25600Hz, EKF2_rk45_400Hz, EKF2_rk45_1000Hz, EKF2_rk45_3200Hz, EKF2_rk45_25600Hz,
      EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz, EKF3_rk45_25600Hz,
      EKF3_rosenbrock_400Hz, EKF3_rosenbrock_1000Hz, EKF3_rosenbrock_3200Hz, EKF3_rosenbrock_25600Hz]
