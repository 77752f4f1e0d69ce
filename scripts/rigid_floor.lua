-- docs/model.md §6.7: the robot on a rigid flat floor, isotropic friction (a plastic
-- sheet covered with cloth) against anisotropic friction (a snake-like floor,
-- gliding along the body easier than across it): forward speed and wave
-- efficiency against the frequency f.
--
--   scincus script scripts/rigid_floor.lua [--values 0.25,0.5,0.75,1] [--set cycles=3]
-- The rigid floor is cheap: there is one scene size (--full changes nothing).
-- Writes <out>/rigid_floor.csv and rigid_floor.png.
local X = require("experiment")

local o = X.parse{name = "rigid_floor", values = {0.25, 0.5, 0.75, 1.0},
                  usage = "frequencies f in Hz (default 0.25,0.5,0.75,1)"}
local floors = X.scenes(o, {
  {label = "isotropic", file = scincus.script_dir .. "/../scenes/rigid_floor_isotropic.yaml"},
  {label = "anisotropic", file = scincus.script_dir .. "/../scenes/rigid_floor_anisotropic.yaml"},
})

local rows, series = {}, {}
for _, fl in ipairs(floors) do
  local scene = X.load(fl.file, o)
  local sets = {}
  for k, f in ipairs(o.values) do sets[k] = {frequency_hz = f} end
  local results = X.sweep(scene, sets, o, fl.label)
  local x, y = {}, {}
  for k, r in ipairs(results) do
    rows[#rows + 1] = {
      floor = fl.label,
      frequency_hz = o.values[k],
      forward_speed_m_s = X.num(r.summary, "forward_speed_m_s"),
      wave_efficiency = X.num(r.summary, "wave_efficiency"),
      body_lengths_per_cycle = X.num(r.summary, "body_lengths_per_cycle"),
      max_joint_torque_N_m = X.num(r.summary, "max_joint_torque_N_m"),
      status = r.status,
    }
    x[k], y[k] = o.values[k], rows[#rows].body_lengths_per_cycle
  end
  series[#series + 1] = {x = x, y = y, label = fl.label .. " friction"}
end

local columns = {"floor", "frequency_hz", "forward_speed_m_s", "wave_efficiency", "body_lengths_per_cycle",
                 "max_joint_torque_N_m", "status"}
scincus.write_csv(o.out .. "/rigid_floor.csv", {columns = columns, rows = rows})
X.plot{file = o.out .. "/rigid_floor.png", series = series,
       title = "Rigid floor: isotropic against anisotropic friction",
       xlabel = "oscillation frequency f (Hz)", ylabel = "forward speed (body lengths per cycle)", xmin = 0}
print()
X.print_table(columns, rows)
