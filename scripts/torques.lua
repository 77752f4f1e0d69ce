-- docs/model.md §6.5: joint torques of the robot swimming subsurface: torque against
-- time for each joint, the torque amplitude against the joint's position along
-- the body, and against the frequency f (granular drag is nearly rate
-- independent: the amplitude should change little with f, unlike in a viscous
-- fluid where it grows linearly).
--
--   scincus script scripts/torques.lua [--full] [--values 0.25,0.5,0.75,1] [--time-f 0.5]
-- Writes <out>/torques.csv (amplitude per joint and f), torques_time.csv,
-- torques_time.png, torques_joint.png and torques_frequency.png.
local X = require("experiment")

local o = X.parse{name = "torques", values = {0.25, 0.5, 0.75, 1.0},
                  usage = "frequencies f in Hz (default 0.25,0.5,0.75,1)",
                  options = {["time-f"] = "the frequency whose torque series is plotted (default: the one nearest 0.5 Hz)"}}
local scene_spec = X.scenes(o, {{label = "subsurface", file = X.scene_file("subsurface_swim", o.full)}})[1]
local scene = X.load(scene_spec.file, o)

local sets = {}
for k, f in ipairs(o.values) do sets[k] = {frequency_hz = f} end
local results = X.sweep(scene, sets, o, "runs", true)

-- Amplitude per joint against f, and against the joint's position s = i / N
-- (joint i links segments i and i + 1, counted from the head).
local rows, by_joint = {}, {}
local n_joints = 0
for k, r in ipairs(results) do
  local amps = r.summary.joint_torque_amplitude_N_m
  if type(amps) == "table" then
    n_joints = math.max(n_joints, #amps)
    for j, a in ipairs(amps) do
      rows[#rows + 1] = {frequency_hz = o.values[k], joint = j, position = j / (#amps + 1),
                         amplitude_N_m = type(a) == "number" and a or X.nan,
                         max_joint_torque_N_m = X.num(r.summary, "max_joint_torque_N_m")}
    end
  end
end
local columns = {"frequency_hz", "joint", "position", "amplitude_N_m", "max_joint_torque_N_m"}
scincus.write_csv(o.out .. "/torques.csv", {columns = columns, rows = rows})

-- Against the joint position, one line per f.
local series = {}
for _, f in ipairs(o.values) do
  local x, y = X.xy(rows, "position", "amplitude_N_m", "frequency_hz", f)
  if #x > 0 then series[#series + 1] = {x = x, y = y, label = string.format("f = %g Hz", f)} end
end
X.plot{file = o.out .. "/torques_joint.png", series = series,
       title = "Joint torque amplitude along the body" .. X.size_note(o),
       xlabel = "joint position from the head (fraction of body length)", ylabel = "torque amplitude (N m)",
       xmin = 0, xmax = 1}

-- Against f, one line per joint.
series = {}
for j = 1, n_joints do
  local x, y = X.xy(rows, "frequency_hz", "amplitude_N_m", "joint", j)
  series[#series + 1] = {x = x, y = y, label = "joint " .. j}
end
X.plot{file = o.out .. "/torques_frequency.png", series = series,
       title = "Joint torque amplitude against frequency",
       xlabel = "oscillation frequency f (Hz)", ylabel = "torque amplitude (N m)", xmin = 0, ymin = 0}

-- Torque against time at one frequency.
local want = tonumber(o.extra["time-f"] or "0.5")
local pick
for k, f in ipairs(o.values) do
  if results[k].status == "ok" and (pick == nil or math.abs(f - want) < math.abs(o.values[pick] - want)) then
    pick = k
  end
end
if pick then
  local jt = results[pick].series.joint_torque
  if not jt then error("the scene has no joint_torque sensor: its series is needed for torque against time", 0) end
  local time_columns = {"t_s"}
  series = {}
  for j = 1, n_joints do
    local col = "torque_N_m_" .. j
    if jt[col] then
      time_columns[#time_columns + 1] = col
      series[#series + 1] = {x = jt.t_s, y = jt[col], label = "joint " .. j, with = "lines"}
    end
  end
  local time_rows = {}
  for i = 1, #jt.t_s do
    local row = {}
    for c, name in ipairs(time_columns) do row[c] = jt[name][i] end
    time_rows[i] = row
  end
  scincus.write_csv(o.out .. "/torques_time.csv", {columns = time_columns, rows = time_rows})
  X.plot{file = o.out .. "/torques_time.png", series = series,
         title = string.format("Joint torques against time, f = %g Hz", o.values[pick]),
         xlabel = "time t (s)", ylabel = "joint torque (N m)", key = "outside"}
end

print()
X.print_table(columns, rows)
