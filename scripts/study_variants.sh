# Shared by the study scripts (sourced, from the repository root): a shipped scenario made into
# a variant for one row of a study, and the LC filter of before the sensor-derived tuning.

# The LC filter's earlier decaying gyro bias and its tuning (0.02 deg/s, 600 s, the turn-on
# bias's initial sigma), as nav lines.
decaying_lc2d="  lc2d:
    gyro_bias_model: gauss_markov
    gyro: {bias_gm_sigma_deg_h: 72.19, bias_gm_tau_s: 600, bias_initial_sigma_deg_h: 1794.5, arw_deg_rt_h: 1.9939}
    odometer: {speed_noise_mps: 0.1}"

# scenario_variant SRC DST NAME [NAV_LINES] [IMU_BLOCK] [APPENDED]: writes scenarios/SRC.yaml
# to DST renamed NAME, with its map paths absolute, NAV_LINES after nav's output_rate_hz, its
# `  imu:` line replaced by IMU_BLOCK and APPENDED at the end (each left out when empty).
scenario_variant() {
  python3 - "scenarios/$1.yaml" "$2" "$PWD" "$3" "${4:-}" "${5:-}" "${6:-}" <<'PY'
import sys
src, dst, root, name, nav, imu, appended = sys.argv[1:8]
out = []
for line in open(src).read().split("\n"):
    line = line.replace("../maps/", root + "/maps/")
    if line.startswith("name:"):
        line = "name: " + name
    elif line.startswith("  imu:") and imu:
        line = imu.rstrip("\n")
    elif line.startswith("  output_rate_hz:") and nav:
        line += "\n" + nav
    out.append(line)
if appended:
    out.append(appended)
open(dst, "w").write("\n".join(out))
PY
}
