# Tuned estimator noise per configuration (calibrate step 5). S_f: diagonal of the
# process noise of the model's states [SI^2/s]; S_h: measurement noise [m^2];
# rms_error on the calibration window (mm, mm, deg). diverged: no usable tuning.
# The estimators run estimator_noise.yaml (step 6).
calibration: {bag: sine, bag_sha256: 9d889664fa2ee1ad442739dbef32fa22206ab896c5882167b9c17a2525f55432,
  date: '2026-12-25T00:49:07+00:00', platform_file: platform_identified.yaml}
configurations:
- model: EKF2
  integrator: fwe
  update_rate: 400.0
  diverged: true
  ekf2_d_y: 0.0
  S_f_ekf2: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
  S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
  rms_error: {q_x_mm: 22.166621517952922, q_y_mm: 3.9415496661261358, alpha_deg: 11.314020278130535}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (50 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF2
  integrator: fwe
  update_rate: 1000.0
  diverged: true
  ekf2_d_y: 0.0
  S_f_ekf2: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
  S_h: [2.7746108196363786e-09, 2.7746108196363786e-09]
  rms_error: {q_x_mm: 8.364164827559886, q_y_mm: 1.0259993417429631, alpha_deg: 4.574153566075792}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (54 recoveries
    in 250 steps: covariance not positive definite)'
- model: EKF2
  integrator: fwe
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  S_f_ekf2: [2.2260376919321293e-10, 2.2706095189888712e-08, 0.0011505661386484256,
    162.5599704885534]
  S_h: [2.7102983187068718e-08, 4.6010789846215234e-09]
  rms_error: {q_x_mm: 0.416171045157624, q_y_mm: 0.05747845544766008, alpha_deg: 0.25901006595871107}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: fwe
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  S_f_ekf2: [4.055302743141564e-10, 9.65124483077274e-08, 0.0022721839174007358, 45.91402728830001]
  S_h: [7.019664458138744e-08, 4.170364895133022e-07]
  rms_error: {q_x_mm: 0.48554484193567987, q_y_mm: 0.0518063063860479, alpha_deg: 0.3059447427845956}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 400.0
  diverged: false
  ekf2_d_y: 0.0
  S_f_ekf2: [3.803474842875097e-10, 1.1487632136129842e-08, 0.0009947511737538118,
    177.9014165077357]
  S_h: [4.712769234340788e-09, 8.609042181269782e-10]
  rms_error: {q_x_mm: 0.4208749058139746, q_y_mm: 0.05666756668767131, alpha_deg: 0.25250283936224005}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 1000.0
  diverged: false
  ekf2_d_y: 0.0
  S_f_ekf2: [7.288230064130611e-10, 1.2237233617880539e-08, 0.0015362721616061195,
    241.52848443590693]
  S_h: [1.1469540148361442e-08, 1.984462670140255e-09]
  rms_error: {q_x_mm: 0.4199428623091645, q_y_mm: 0.05692896438934225, alpha_deg: 0.25193963662498836}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  S_f_ekf2: [2.452769835249912e-07, 3.377856196761055e-08, 0.0024037937529078966,
    337.3290240564042]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  rms_error: {q_x_mm: 0.4153991185657527, q_y_mm: 0.05695972637767511, alpha_deg: 0.25377963551255006}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk4
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  S_f_ekf2: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908,
    167.49637386705757]
  S_h: [6.231173567134035e-08, 2.3054717359647914e-07]
  rms_error: {q_x_mm: 0.28596902103323907, q_y_mm: 0.06049086052153914, alpha_deg: 0.2829806246488664}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 400.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  S_f_ekf2: [3.803474842875097e-10, 1.1487632136129842e-08, 0.0009947511737538118,
    177.9014165077357]
  S_h: [4.712769234340788e-09, 8.609042181269782e-10]
  rms_error: {q_x_mm: 0.42076751156188735, q_y_mm: 0.05666541927546299, alpha_deg: 0.2525181327879278}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  S_f_ekf2: [7.288230064130611e-10, 1.2237233617880539e-08, 0.0015362721616061195,
    241.52848443590693]
  S_h: [1.1469540148361442e-08, 1.984462670140255e-09]
  rms_error: {q_x_mm: 0.41994139703964456, q_y_mm: 0.05692893784417811, alpha_deg: 0.2519400617069587}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  S_f_ekf2: [2.452769835249912e-07, 3.377856196761055e-08, 0.0024037937529078966,
    337.3290240564042]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  rms_error: {q_x_mm: 0.4153991067216045, q_y_mm: 0.05695972612635662, alpha_deg: 0.25377963910359885}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  S_f_ekf2: [8.242907551445875e-06, 3.1916105017032573e-07, 0.0028949049990579807,
    153.5558670043055]
  S_h: [4.887696166845684e-08, 3.3015599926162574e-07]
  rms_error: {q_x_mm: 0.29369505842608146, q_y_mm: 0.0600858283573036, alpha_deg: 0.285953480676777}
  evaluations: 48
  message: ''
- model: EKF3
  integrator: fwe
  update_rate: 400.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
  rms_error: {q_x_mm: 22.01315783835613, q_y_mm: 3.911128695257513, alpha_deg: 12.322689253364452}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF3
  integrator: fwe
  update_rate: 1000.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [2.7746108196363786e-09, 2.7746108196363786e-09]
  rms_error: {q_x_mm: 22.324255082369625, q_y_mm: 3.995960131554252, alpha_deg: 11.433401704205933}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
    in 250 steps: covariance not positive definite)'
- model: EKF3
  integrator: fwe
  update_rate: 3200.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [8.878754622836418e-09, 8.878754622836418e-09]
  rms_error: {q_x_mm: 22.350821339696605, q_y_mm: 4.0130128231987525, alpha_deg: 11.681716092787791}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
    in 800 steps: covariance not positive definite)'
- model: EKF3
  integrator: fwe
  update_rate: 25600.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [7.103003698269137e-08, 7.103003698269137e-08]
  rms_error: {q_x_mm: 2.904078618904131, q_y_mm: 1.4530712934148307, alpha_deg: 9.40087798122127}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (6400 recoveries
    in 6400 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 400.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
  rms_error: {q_x_mm: 22.01315783835613, q_y_mm: 3.911128695257513, alpha_deg: 12.322689253364452}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 1000.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [2.7746108196363786e-09, 2.7746108196363786e-09]
  rms_error: {q_x_mm: 22.324255082369625, q_y_mm: 3.995960131554252, alpha_deg: 11.433401704205933}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
    in 250 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 3200.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [8.878754622836418e-09, 8.878754622836418e-09]
  rms_error: {q_x_mm: 22.350821339696605, q_y_mm: 4.0130128231987525, alpha_deg: 11.681716092787791}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
    in 800 steps: covariance not positive definite)'
- model: EKF3
  integrator: rk4
  update_rate: 25600.0
  diverged: false
  S_f_ekf3: [2.4670581952204432e-11, 2.7161226702868683e-09, 1.2900267874887302e-09,
    0.0001872705227964189, 0.03602868555717656, 0.1305712082494908]
  S_h: [2.9796118823222645e-05, 1.4694910861387782e-10]
  rms_error: {q_x_mm: 1.0937338170880677, q_y_mm: 0.1327622287602537, alpha_deg: 0.46391886187434644}
  evaluations: 61
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 400.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [1.799712972361304e-10, 3.7459555706648395e-09, 3.3027455955488096e-08,
    0.0374595557066484, 0.00536800142031189, 0.15796563661481822]
  S_h: [6.11521835822342e-09, 3.380024931668281e-09]
  rms_error: {q_x_mm: 0.6456692944198493, q_y_mm: 0.08143113573490851, alpha_deg: 0.3434722403981045}
  evaluations: 36
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [3.340088195502164e-10, 6.952120796260713e-09, 1.4535494447796534e-08,
    0.028536358973010566, 0.009962476490847404, 0.11097938391616756]
  S_h: [2.8373091938684488e-08, 5.152478193221716e-09]
  rms_error: {q_x_mm: 0.5960649908013378, q_y_mm: 0.08879557140626149, alpha_deg: 0.3037106426083045}
  evaluations: 26
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [3.340088195502164e-10, 2.1984536284807257e-08, 1.4535494447796534e-08,
    0.028536358973010566, 0.009962476490847404, 0.11097938391616756]
  S_h: [9.079389420379042e-08, 1.6487930218309503e-08]
  rms_error: {q_x_mm: 0.592085003357892, q_y_mm: 0.08526947248365983, alpha_deg: 0.28618569903092217}
  evaluations: 20
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [3.0041182247770733e-10, 8.850365032004553e-08, 3.930728954550177e-09,
    0.009063307535680444, 0.028266328848542202, 0.07122447257280015]
  S_h: [8.438517484284866e-06, 3.460495523421231e-08]
  rms_error: {q_x_mm: 1.0993092961237403, q_y_mm: 0.13196880399538097, alpha_deg: 0.4536556204097361}
  evaluations: 32
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 400.0
  diverged: false
  S_f_ekf3: [4.030725096856147e-11, 8.355703232205537e-10, 3.763421301664865e-09,
    0.004486863169071053, 0.0022001708691929255, 2.421482172063264]
  S_h: [8.280667388807903e-10, 1.6215228604731974e-10]
  rms_error: {q_x_mm: 0.5847494924253641, q_y_mm: 0.09797214576487542, alpha_deg: 0.31792209336198013}
  evaluations: 61
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 1000.0
  diverged: false
  S_f_ekf3: [3.532725525953111e-11, 2.1654216597535557e-08, 2.8077618397386438e-09,
    0.006282936566717715, 0.0026351740094569622, 0.744154640138617]
  S_h: [1.750814922582018e-09, 3.3053330201800033e-10]
  rms_error: {q_x_mm: 0.5720221497146334, q_y_mm: 0.08797782041597246, alpha_deg: 0.2883640708244562}
  evaluations: 61
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 3200.0
  diverged: false
  S_f_ekf3: [5.552313909912638e-11, 2.264557560088404e-08, 3.074111044136534e-09,
    0.005725284250894974, 0.0015108033135601672, 0.6464835867483967]
  S_h: [6.456364198705407e-09, 9.526545468301136e-10]
  rms_error: {q_x_mm: 0.56644423167965, q_y_mm: 0.0906554875029426, alpha_deg: 0.2901026352950926}
  evaluations: 61
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 25600.0
  diverged: false
  S_f_ekf3: [4.593581828251515e-11, 4.186275424355985e-08, 4.253697580197435e-09,
    0.0016332188370809183, 0.001298064644584104, 0.5714408802294139]
  S_h: [5.595628325867731e-07, 2.0100990982006733e-09]
  rms_error: {q_x_mm: 1.09515552996407, q_y_mm: 0.13324460368443664, alpha_deg: 0.4639308026354297}
  evaluations: 48
  message: ''
