# Tuned estimator noise per configuration (calibrate step 5). S_f: diagonal of the
# process noise of the model's states [SI^2/s]; S_h: measurement noise [m^2];
# rms_error on the calibration window (mm, mm, deg). diverged: no usable tuning.
# The estimators run estimator_noise.yaml (step 6).
calibration: {bag: sine, bag_sha256: 9d889664fa2ee1ad442739dbef32fa22206ab896c5882167b9c17a2525f55432,
  date: '2026-12-24T23:10:37+00:00', platform_file: platform_identified.yaml}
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
    337.32902405640414]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  rms_error: {q_x_mm: 0.4153991185657525, q_y_mm: 0.05695972637767504, alpha_deg: 0.25377963551255023}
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
    337.32902405640414]
  S_h: [4.2644045309007505e-08, 7.439413267666924e-09]
  rms_error: {q_x_mm: 0.41539910672160446, q_y_mm: 0.05695972612635659, alpha_deg: 0.25377963910359896}
  evaluations: 61
  message: ''
- model: EKF2
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  ekf2_d_y: 0.0
  rk45_max_substeps: 512
  S_f_ekf2: [1.2109987660203194e-05, 4.305040231967136e-07, 0.005503558745112908,
    167.49637386705757]
  S_h: [6.231173567134035e-08, 2.3054717359647914e-07]
  rms_error: {q_x_mm: 0.2859690210286235, q_y_mm: 0.06049086052212445, alpha_deg: 0.28298062465369384}
  evaluations: 61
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
  S_f_ekf3: [1.1184349225863305e-10, 1.1436359508093823e-08, 2.2648209322486406e-08,
    0.01138874385787919, 0.005722221318346062, 0.34803019056702406]
  S_h: [8.571795169261224e-09, 1.058076934241213e-09]
  rms_error: {q_x_mm: 0.5804471602173237, q_y_mm: 0.08969303426805347, alpha_deg: 0.321931177004341}
  evaluations: 64
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 1000.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [2.7837847707070744e-10, 1.5273719223708022e-07, 1.1740320768093883e-08,
    0.028765549081344096, 0.01638751769555471, 0.0279889362416127]
  S_h: [1.4524214666512209e-08, 1.7459134901698318e-09]
  rms_error: {q_x_mm: 0.5639914274396827, q_y_mm: 0.08859911415237783, alpha_deg: 0.2995266344586743}
  evaluations: 56
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 3200.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [6.225145103864147e-10, 1.7607774600924621e-07, 2.625389761318697e-08,
    0.03207664061013922, 0.036646035505488075, 0.004064435324368289]
  S_h: [3.7070176806000015e-08, 4.745103391091539e-09]
  rms_error: {q_x_mm: 0.5644763158497127, q_y_mm: 0.0893868651888551, alpha_deg: 0.29068401039051533}
  evaluations: 39
  message: ''
- model: EKF3
  integrator: rk45
  update_rate: 25600.0
  diverged: false
  rk45_max_substeps: 512
  S_f_ekf3: [6.834118889018893e-10, 7.686617563180326e-08, 7.231923006219844e-08,
    0.006367266833314156, 0.015187893259151531, 0.015714929642400625]
  S_h: [1.903361308951921e-06, 1.9643685075326398e-08]
  rms_error: {q_x_mm: 1.1004775845104053, q_y_mm: 0.1323690744160804, alpha_deg: 0.45575869302838573}
  evaluations: 61
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 400.0
  diverged: true
  S_f_ekf3: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
  S_h: [1.1098443278545518e-09, 1.1098443278545518e-09]
  rms_error: {q_x_mm: 9.576758903416383, q_y_mm: 1.1908905986909577, alpha_deg: 5.384541161241427}
  evaluations: 5
  message: 'diverges in the first 0.25 s with every start value tried (24 recoveries
    in 100 steps: covariance not positive definite)'
- model: EKF3
  integrator: rosenbrock
  update_rate: 1000.0
  diverged: false
  S_f_ekf3: [1.3509854417103752e-08, 5.456978276739012e-07, 2.4365462876042383e-06,
    0.11070217111385572, 1.1051798810714066, 128.542320044567]
  S_h: [4.148769406215971e-08, 6.064005411512605e-09]
  rms_error: {q_x_mm: 0.5729011751428504, q_y_mm: 0.0844466887877091, alpha_deg: 0.2895824740138063}
  evaluations: 65
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 3200.0
  diverged: false
  S_f_ekf3: [4.471267387524546e-09, 1.16956241747361e-05, 4.169916660665617e-07, 1.43195963511173,
    2.224839832012992, 113.57289473119651]
  S_h: [1.157344021527833e-05, 1.2873790824214462e-06]
  rms_error: {q_x_mm: 0.5841338273230603, q_y_mm: 0.08422072999684756, alpha_deg: 0.29844757567079766}
  evaluations: 64
  message: ''
- model: EKF3
  integrator: rosenbrock
  update_rate: 25600.0
  diverged: false
  S_f_ekf3: [4.212121067056079e-08, 5.000659866925419e-06, 8.270895614535177e-08,
    0.32552888364234966, 0.4106393211150326, 264.29720731710154]
  S_h: [0.005700160523101836, 4.578522167355434e-06]
  rms_error: {q_x_mm: 1.099523818589878, q_y_mm: 0.13171687365094614, alpha_deg: 0.45080887607019837}
  evaluations: 61
  message: ''
