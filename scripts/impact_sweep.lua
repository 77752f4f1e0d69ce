-- docs/model.md §2: the impact validation of the medium. The 6.35 cm, 385 g
-- aluminium sphere hits the levelled bed at 0.5 to 3 m/s: peak acceleration
-- and penetration depth against the impact speed, and the acceleration against
-- time of every impact overlaid.
--
--   scincus script scripts/impact_sweep.lua [--full] [--values 0.5,1,1.5,2,2.5,3]
-- The scene (scenes/impact_sphere.yaml) has a reduced bed by default; --full
-- uses the study's bed (188 x 62 particle diameters, filled 24 deep).
-- Writes <out>/impact_sweep.csv, impact_peak.png, impact_depth.png and
-- impact_acceleration.png.
local X = require("experiment")

local o = X.parse{name = "impact_sweep", values = {0.5, 1.0, 1.5, 2.0, 2.5, 3.0},
                  usage = "impact speeds in m/s (default 0.5 to 3 by 0.5)"}
local spec = X.scenes(o, {{label = "impact", file = scincus.script_dir .. "/../scenes/impact_sphere.yaml"}})[1]
local scene = scincus.load(spec.file)
if o.full then scene:set{bed_length_pd = 188, bed_width_pd = 62, fill_pd = 24} end
for _, kv in ipairs(o.sets) do scene:set(kv[1], kv[2]) end

local sets = {}
for k, v in ipairs(o.values) do sets[k] = {impact_speed_m_s = v} end
local results = X.sweep(scene, sets, o, "runs", true)

local rows, curves = {}, {}
for k, r in ipairs(results) do
  rows[k] = {
    impact_speed_m_s = o.values[k],
    peak_acceleration_g = X.num(r.summary, "peak_acceleration_g"),
    peak_acceleration_time_s = X.num(r.summary, "peak_acceleration_time_s"),
    penetration_depth_m = X.num(r.summary, "penetration_depth_m"),
    status = r.status,
  }
  local acc = r.series and r.series.accelerometer
  if acc and acc.t_s and acc.a_g then
    -- time from the first contact (the first sample with a force), in ms
    local t0
    for i = 1, #acc.t_s do
      if acc.a_g[i] > 0.05 then t0 = acc.t_s[i]; break end
    end
    t0 = t0 or 0
    local t, a = {}, {}
    for i = 1, #acc.t_s do
      t[#t + 1] = 1000 * (acc.t_s[i] - t0)
      a[#a + 1] = acc.a_g[i]
    end
    curves[#curves + 1] = {x = t, y = a, label = string.format("%g m/s", o.values[k]), with = "lines"}
  end
end

local columns = {"impact_speed_m_s", "peak_acceleration_g", "peak_acceleration_time_s", "penetration_depth_m",
                 "status"}
scincus.write_csv(o.out .. "/impact_sweep.csv", {columns = columns, rows = rows})
local x, peak = X.xy(rows, "impact_speed_m_s", "peak_acceleration_g")
local _, depth = X.xy(rows, "impact_speed_m_s", "penetration_depth_m")
local depth_mm = {}
for i, d in ipairs(depth) do depth_mm[i] = 1000 * d end
X.plot{file = o.out .. "/impact_peak.png", series = {{x = x, y = peak, label = "simulation"}},
       title = "Peak acceleration of the sphere against impact speed" .. X.size_note(o, " (reduced bed)"),
       xlabel = "impact speed (m/s)", ylabel = "peak acceleration (g)", xmin = 0, ymin = 0}
X.plot{file = o.out .. "/impact_depth.png", series = {{x = x, y = depth_mm, label = "simulation"}},
       title = "Penetration depth against impact speed" .. X.size_note(o, " (reduced bed)"),
       xlabel = "impact speed (m/s)", ylabel = "penetration depth (mm)", xmin = 0, ymin = 0}
X.plot{file = o.out .. "/impact_acceleration.png", series = curves,
       title = "Sphere acceleration during the impact",
       xlabel = "time from first contact (ms)", ylabel = "acceleration (g)", key = "top right"}
print()
X.print_table(columns, rows)
