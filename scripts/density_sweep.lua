-- docs/model.md §6.2: the effect of the particle density (1.06, 1.5, 2.5 g/cm^3) on
-- the wave efficiency eta of subsurface swimming, at one or more frequencies.
--
--   scincus script scripts/density_sweep.lua [--full] [--values 1060,1500,2500] [--freqs 0.5]
-- Writes <out>/density_sweep.csv and density_sweep.png (eta against density,
-- one line per frequency).
local X = require("experiment")

local o = X.parse{name = "density_sweep", values = {1060, 1500, 2500},
                  usage = "particle densities in kg/m^3 (default 1060,1500,2500)",
                  options = {freqs = "frequencies in Hz (default 0.5)"}}
local freqs = o.extra.freqs and X.numbers(o.extra.freqs) or {0.5}
local scene_spec = X.scenes(o, {{label = "subsurface", file = X.scene_file("subsurface_swim", o.full)}})[1]
local scene = X.load(scene_spec.file, o)

local sets = {}
for _, rho in ipairs(o.values) do
  for _, f in ipairs(freqs) do sets[#sets + 1] = {density_kg_m3 = rho, frequency_hz = f} end
end
local results = X.sweep(scene, sets, o, "runs")

local rows = {}
for k, r in ipairs(results) do
  rows[k] = {
    density_kg_m3 = sets[k].density_kg_m3,
    frequency_hz = sets[k].frequency_hz,
    forward_speed_m_s = X.num(r.summary, "forward_speed_m_s"),
    wavelength_m = X.num(r.summary, "wavelength_m"),
    wave_efficiency = X.num(r.summary, "wave_efficiency"),
    body_lengths_per_cycle = X.num(r.summary, "body_lengths_per_cycle"),
    max_joint_torque_N_m = X.num(r.summary, "max_joint_torque_N_m"),
    status = r.status,
  }
end

local columns = {"density_kg_m3", "frequency_hz", "forward_speed_m_s", "wavelength_m", "wave_efficiency",
                 "body_lengths_per_cycle", "max_joint_torque_N_m", "status"}
scincus.write_csv(o.out .. "/density_sweep.csv", {columns = columns, rows = rows})
local series = {}
for _, f in ipairs(freqs) do
  local x, y = X.xy(rows, "density_kg_m3", "wave_efficiency", "frequency_hz", f)
  series[#series + 1] = {x = x, y = y, label = string.format("f = %g Hz", f)}
end
X.plot{file = o.out .. "/density_sweep.png", series = series,
       title = "Wave efficiency against particle density" .. X.size_note(o),
       xlabel = "particle density (kg/m^3)", ylabel = "wave efficiency eta = v_x / v_w (1)"}
print()
X.print_table(columns, rows)
