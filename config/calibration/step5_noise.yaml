# Step 5: S_f and S_h per estimator configuration, tuned by Nelder-Mead on the log10 of
# the diagonals, minimising the mean squared q error (mm, mm, deg) against the camera
# on the most active window of the calibration bag.
calibration_step:
  step: 5
  name: noise
  date: '2026-12-14T02:03:39+00:00'
  bag: sine
  bag_path: bags/sine
  bag_sha256: ab3b37704e7b61959aa628064ac8ffd95ede664d0702cb0427879068f35dc7f8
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
      EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz, EKF3_rk45_25600Hz]
  upstream: {length_map: 17000020dc810d493fd0abdc0a127bf0b90d000e91a271ad03d52e804f6d949e,
    reduced: f0a40834a7fdac5d3e7c3c4700d6f9b535a6accd585c30fd5d204a2277859a18}
  seconds: 398.06
  result:
    noise_file: noise_tuning.yaml
    tuning_windows_s:
      400Hz: [13.0009, 23.0009]
      1000Hz: [13.0009, 23.0009]
      3200Hz: [13.0009, 23.0009]
      25600Hz: [11.5009, 14.6249]
    configurations:
    - model: EKF2
      integrator: fwe
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
      S_h: [8.593652081112863e-10, 8.593652081112863e-10]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.946317245832194, q_y_mm: 4.7988803920816645, alpha_deg: 9.729862397764393}
      recoveries: 100
      evaluations: 5
      seconds: 0.3
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF2
      integrator: fwe
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-08, 0.0001, 1000.0]
      S_h: [2.148413020278215e-09, 2.148413020278215e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.97016775356862, q_y_mm: 4.791713329408839, alpha_deg: 9.287092842782707}
      recoveries: 125
      evaluations: 5
      seconds: 0.3
      message: 'diverges in the first 0.25 s with every start value tried (125 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF2
      integrator: fwe
      update_rate: 3200.0
      status: ok
      S_f: [4.5022804649911945e-08, 3.167604413907986e-05, 0.0022611474382575932,
        637.7409196006128]
      S_h: [3.346378029018755e-08, 6.146059699242626e-08]
      cost: 0.02747956149931708
      cost_start: 266.10997711519076
      rms_error: {q_x_mm: 0.08651609637719357, q_y_mm: 0.02415027494447655, alpha_deg: 0.13932440843971103}
      recoveries: 0
      evaluations: 63
      seconds: 17.7
      message: ''
    - model: EKF2
      integrator: fwe
      update_rate: 25600.0
      status: ok
      S_f: [3.875811489965269e-08, 2.515087015962649e-05, 0.007633124238426796, 1384.677607573839]
      S_h: [3.9693202918220997e-07, 1.4420316319658022e-07]
      cost: 0.12558823059086388
      cost_start: 0.16512789506981737
      rms_error: {q_x_mm: 0.2585832143355148, q_y_mm: 0.03566338810120965, alpha_deg: 0.23968953795257644}
      recoveries: 0
      evaluations: 32
      seconds: 27.3
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 400.0
      status: ok
      S_f: [2.16184151155923e-10, 1.2275991113961718e-08, 0.0007660290987332559, 157.0021922131896]
      S_h: [1.4320379642028831e-09, 2.2655923199357887e-09]
      cost: 0.02828460143540108
      cost_start: 0.04283477832906588
      rms_error: {q_x_mm: 0.08676583732136653, q_y_mm: 0.024036782367134895, alpha_deg: 0.1420511316489884}
      recoveries: 0
      evaluations: 40
      seconds: 25.2
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 1000.0
      status: ok
      S_f: [2.404500527199749e-10, 1.8969103498564882e-08, 0.0007313134973763891,
        177.0708318936576]
      S_h: [4.022243245213764e-09, 5.496400640141255e-09]
      cost: 0.02663966183825143
      cost_start: 0.026725501630221
      rms_error: {q_x_mm: 0.08560592127066974, q_y_mm: 0.023866772216923862, alpha_deg: 0.13690020184644286}
      recoveries: 0
      evaluations: 61
      seconds: 8.9
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 3200.0
      status: ok
      S_f: [1.9645780741776208e-10, 2.3324550351122362e-08, 0.0007763727907038406,
        199.0831931086976]
      S_h: [1.3720109257153968e-08, 1.8874868841370316e-08]
      cost: 0.02689425857525715
      cost_start: 0.02690114768308316
      rms_error: {q_x_mm: 0.08601115921336237, q_y_mm: 0.023897760781922062, alpha_deg: 0.13756902302350194}
      recoveries: 0
      evaluations: 61
      seconds: 14.7
      message: ''
    - model: EKF2
      integrator: rk4
      update_rate: 25600.0
      status: ok
      S_f: [3.5575974889836964e-10, 1.3230783744668208e-08, 0.012429678088478153,
        124.74316681733765]
      S_h: [1.6021887382232484e-07, 5.596338439030918e-08]
      cost: 0.1176264936472218
      cost_start: 0.1613590332882402
      rms_error: {q_x_mm: 0.24172566130039763, q_y_mm: 0.03485283693833059, alpha_deg: 0.2407913579708736}
      recoveries: 0
      evaluations: 26
      seconds: 27.5
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 400.0
      status: ok
      S_f: [2.1544346900318779e-10, 2.1544346900318866e-08, 0.00021544346900318823,
        100.0]
      S_h: [1.8514462157614194e-09, 1.8514462157614194e-09]
      cost: 0.029090150547582953
      cost_start: 0.0419926031086314
      rms_error: {q_x_mm: 0.08963762957395068, q_y_mm: 0.02397250178385998, alpha_deg: 0.14311032482029026}
      recoveries: 0
      evaluations: 15
      seconds: 25.3
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 1000.0
      status: ok
      S_f: [1.351925776950478e-10, 4.743538768401904e-08, 0.0004931525832412498, 172.63147158357236]
      S_h: [3.3483639553591376e-09, 4.040924952691342e-09]
      cost: 0.026783757988157682
      cost_start: 0.0279362235606566
      rms_error: {q_x_mm: 0.08647289025554383, q_y_mm: 0.02382386478671745, alpha_deg: 0.13688908176196726}
      recoveries: 0
      evaluations: 31
      seconds: 25.5
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 3200.0
      status: ok
      S_f: [4.275164682656276e-10, 4.743538768401904e-08, 0.0004931525832412498, 172.63147158357236]
      S_h: [1.0714764657149247e-08, 1.2930959848612303e-08]
      cost: 0.02701898311027309
      cost_start: 0.027019149625726435
      rms_error: {q_x_mm: 0.08680908688395726, q_y_mm: 0.023851890255361698, alpha_deg: 0.13752909828793625}
      recoveries: 0
      evaluations: 18
      seconds: 25.8
      message: ''
    - model: EKF2
      integrator: rk45
      update_rate: 25600.0
      status: ok
      S_f: [6.275083590166585e-10, 6.962562730197171e-08, 0.0007238490005074358, 253.3883475588878]
      S_h: [1.2581698973205188e-07, 3.271302836304093e-08]
      cost: 0.12834700088711365
      cost_start: 0.15499740395733777
      rms_error: {q_x_mm: 0.2613061722270154, q_y_mm: 0.03593912105119303, alpha_deg: 0.2424344546908436}
      recoveries: 0
      evaluations: 11
      seconds: 45.3
      message: ''
    - model: EKF3
      integrator: fwe
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [8.593652081112863e-10, 8.593652081112863e-10]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.946317245832194, q_y_mm: 4.7980708298395776, alpha_deg: 9.729862397764393}
      recoveries: 100
      evaluations: 5
      seconds: 0.8
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [2.148413020278215e-09, 2.148413020278215e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.89308422079014, q_y_mm: 4.762154031950763, alpha_deg: 9.300425970584005}
      recoveries: 250
      evaluations: 5
      seconds: 1.0
      message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 3200.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [6.8749216648902935e-09, 6.8749216648902935e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.95623936320575, q_y_mm: 4.7806116496764535, alpha_deg: 9.276826766838466}
      recoveries: 800
      evaluations: 5
      seconds: 3.3
      message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
        in 800 steps: covariance not positive definite)'
    - model: EKF3
      integrator: fwe
      update_rate: 25600.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [5.499937331912237e-08, 5.499937331912237e-08]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 15.060740101972984, q_y_mm: 4.825696327954892, alpha_deg: 9.2720236400654}
      recoveries: 6400
      evaluations: 5
      seconds: 18.9
      message: 'diverges in the first 0.25 s with every start value tried (6400 recoveries
        in 6400 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 400.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [8.593652081112863e-10, 8.593652081112863e-10]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.946317245832194, q_y_mm: 4.7980708298395776, alpha_deg: 9.729862397764393}
      recoveries: 100
      evaluations: 5
      seconds: 0.2
      message: 'diverges in the first 0.25 s with every start value tried (100 recoveries
        in 100 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 1000.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [2.148413020278215e-09, 2.148413020278215e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.89308422079014, q_y_mm: 4.762154031950763, alpha_deg: 9.300425970584005}
      recoveries: 250
      evaluations: 5
      seconds: 0.5
      message: 'diverges in the first 0.25 s with every start value tried (250 recoveries
        in 250 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 3200.0
      status: diverged
      S_f: [1.0e-10, 1.0e-10, 1.0e-08, 0.001, 0.001, 1.0]
      S_h: [6.8749216648902935e-09, 6.8749216648902935e-09]
      cost: null
      cost_start: null
      rms_error: {q_x_mm: 16.95623936320575, q_y_mm: 4.7806116496764535, alpha_deg: 9.276826766838466}
      recoveries: 800
      evaluations: 5
      seconds: 1.3
      message: 'diverges in the first 0.25 s with every start value tried (800 recoveries
        in 800 steps: covariance not positive definite)'
    - model: EKF3
      integrator: rk4
      update_rate: 25600.0
      status: ok
      S_f: [1.0617289170847258e-09, 5.3978811451862495e-11, 7.331896243837994e-10,
        0.00036749177508889954, 0.0006081590181356565, 0.9684676973745328]
      S_h: [6.87677333579895e-06, 2.856022612908824e-08]
      cost: 0.0475500677436122
      cost_start: 0.05796006083464378
      rms_error: {q_x_mm: 0.1512795054467362, q_y_mm: 0.023530209366767998, alpha_deg: 0.15527687600721227}
      recoveries: 0
      evaluations: 37
      seconds: 25.3
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 400.0
      status: ok
      S_f: [6.074468730397131e-10, 5.355756219248851e-11, 6.074468730397131e-08, 7.250226302712226e-05,
        0.006074468730397131, 0.025615822237947294]
      S_h: [5.220187084663253e-09, 1.0446134157184423e-09]
      cost: 0.014250519990485194
      cost_start: 0.015580310512144452
      rms_error: {q_x_mm: 0.06687282217423461, q_y_mm: 0.020771009322835116, alpha_deg: 0.09668045726334297}
      recoveries: 0
      evaluations: 42
      seconds: 25.9
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 1000.0
      status: ok
      S_f: [1.9209156763526226e-09, 5.355756219248851e-11, 6.074468730397131e-08,
        7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
      S_h: [1.305046771165813e-08, 2.6115335392961053e-09]
      cost: 0.013983455393317747
      cost_start: 0.013984476737170098
      rms_error: {q_x_mm: 0.06650934194280854, q_y_mm: 0.02078378988043525, alpha_deg: 0.09554055110715153}
      recoveries: 0
      evaluations: 17
      seconds: 25.3
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 3200.0
      status: ok
      S_f: [6.0744687303971314e-09, 5.355756219248851e-11, 6.074468730397131e-08,
        7.250226302712226e-05, 0.006074468730397131, 0.025615822237947294]
      S_h: [4.176149667730604e-08, 8.356907325747542e-09]
      cost: 0.01397860434606656
      cost_start: 0.013981453539916719
      rms_error: {q_x_mm: 0.06650735440405195, q_y_mm: 0.02078431444862093, alpha_deg: 0.09551643015283412}
      recoveries: 0
      evaluations: 13
      seconds: 26.1
      message: ''
    - model: EKF3
      integrator: rk45
      update_rate: 25600.0
      status: ok
      S_f: [2.7373134031655972e-09, 7.634658431085577e-11, 7.00151390353648e-08, 0.00044374438792343273,
        0.0024142909799638092, 0.04122982456084374]
      S_h: [2.0447835979856524e-06, 1.5693164394074918e-08]
      cost: 0.048472832859283575
      cost_start: 0.057101779960302676
      rms_error: {q_x_mm: 0.1513014135600565, q_y_mm: 0.02367844917754626, alpha_deg: 0.158177261825329}
      recoveries: 0
      evaluations: 28
      seconds: 25.5
      message: ''
  fit:
    diverged: [EKF2_fwe_400Hz, EKF2_fwe_1000Hz, EKF3_fwe_400Hz, EKF3_fwe_1000Hz, EKF3_fwe_3200Hz,
      EKF3_fwe_25600Hz, EKF3_rk4_400Hz, EKF3_rk4_1000Hz, EKF3_rk4_3200Hz]
    ok: [EKF2_fwe_3200Hz, EKF2_fwe_25600Hz, EKF2_rk4_400Hz, EKF2_rk4_1000Hz, EKF2_rk4_3200Hz,
      EKF2_rk4_25600Hz, EKF2_rk45_400Hz, EKF2_rk45_1000Hz, EKF2_rk45_3200Hz, EKF2_rk45_25600Hz,
      EKF3_rk4_25600Hz, EKF3_rk45_400Hz, EKF3_rk45_1000Hz, EKF3_rk45_3200Hz, EKF3_rk45_25600Hz]
