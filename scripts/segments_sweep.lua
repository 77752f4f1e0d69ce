-- docs/model.md §6.4: the effect of the number of segments N (5 to 48, the body's
-- length, width, height and mass held) on the wave efficiency and the speed
-- of subsurface swimming.
--
--   scincus script scripts/segments_sweep.lua [--full] [--values 5,7,10,15,24,48]
-- Writes <out>/segments_sweep.csv and segments_sweep.png (eta and the speed in
-- body lengths per cycle against N).
local X = require("experiment")

local o = X.parse{name = "segments_sweep", values = {5, 7, 10, 15, 24, 48},
                  usage = "segment counts N (default 5,7,10,15,24,48)"}
local scene_spec = X.scenes(o, {{label = "subsurface", file = X.scene_file("subsurface_swim", o.full)}})[1]
local scene = X.load(scene_spec.file, o)

local sets = {}
for k, n in ipairs(o.values) do
  local count = math.tointeger(n)
  if not count then error("segment counts are integers, got " .. n, 0) end
  sets[k] = {segments = count}
end
local results = X.sweep(scene, sets, o, "runs")

local rows = {}
for k, r in ipairs(results) do
  rows[k] = {
    segments = sets[k].segments,
    forward_speed_m_s = X.num(r.summary, "forward_speed_m_s"),
    wavelength_m = X.num(r.summary, "wavelength_m"),
    wave_efficiency = X.num(r.summary, "wave_efficiency"),
    body_lengths_per_cycle = X.num(r.summary, "body_lengths_per_cycle"),
    max_joint_torque_N_m = X.num(r.summary, "max_joint_torque_N_m"),
    status = r.status,
  }
end

local columns = {"segments", "forward_speed_m_s", "wavelength_m", "wave_efficiency", "body_lengths_per_cycle",
                 "max_joint_torque_N_m", "status"}
scincus.write_csv(o.out .. "/segments_sweep.csv", {columns = columns, rows = rows})
local x, eta = X.xy(rows, "segments", "wave_efficiency")
local _, blc = X.xy(rows, "segments", "body_lengths_per_cycle")
X.plot{file = o.out .. "/segments_sweep.png",
       series = {{x = x, y = eta, label = "wave efficiency eta = v_x / v_w"},
                 {x = x, y = blc, label = "speed (body lengths per cycle)"}},
       title = "Effect of the segment count at fixed body length" .. X.size_note(o),
       xlabel = "number of segments N", ylabel = "eta (1); speed (body lengths / cycle)"}
print()
X.print_table(columns, rows)
