-- The same swim on two engines: the reduced subsurface swim (or --scenes
-- FILE) with its bed stepped by the dem engine and by LAMMPS
-- (contact/lammps_bed: the same bed from the bed cache, the same law, robot
-- and gait), compared.
--
--   scincus script scripts/engines_agree.lua [--steps N | --cycles C] [--full] [--scenes FILE]
--       [--set KEY=VALUE]... [--out DIR] [--jobs 1|2 | --processes P]
--
-- --steps N (default 3000): a window of N steps from the start (the bodies
--   growing into the bed, the robot relaxing): each segment's force along
--   and across its axis every step (segment_forces at every step), and the
--   largest difference between the engines over the window, relative to that
--   force's largest magnitude.
-- --cycles C: whole swims of C gait cycles (the first one is the start-up):
--   forward speed, wave efficiency and each joint's torque fundamental on
--   both engines, their difference, and the cycle-to-cycle standard error
--   of speed and efficiency (which needs C >= 3).
-- --processes P: one engine after the other, the dem engine on P threads and
--   LAMMPS over P MPI processes (`mpirun -np P`, the sweep's ntasks), instead
--   of both at once on a thread each (--jobs 2), where LAMMPS alone takes
--   about three times as long as the dem engine.
-- The bed's contact plugin must be named `dem` in the scene (as in
-- scenes/*swim*.yaml). Writes <out>/engines_agree.csv.
local X = require("experiment")

local o = X.parse{name = "engines_agree", values = {},
                  options = {steps = "steps of the window (default 3000)",
                             cycles = "whole swims of this many cycles instead of a window",
                             processes = "dem on P threads, then LAMMPS over P MPI processes"}}
local spec = X.scenes(o, {{label = "subsurface", file = X.scene_file("subsurface_swim", o.full)}})[1]
local scene = X.load(spec.file, o)
local cycles = o.extra.cycles and math.tointeger(tonumber(o.extra.cycles))
local steps = math.tointeger(tonumber(o.extra.steps or "3000"))
if o.extra.cycles and (not cycles or cycles < 1) then error("--cycles needs a positive integer", 0) end
if not steps or steps < 1 then error("--steps needs a positive integer", 0) end
local dt = scene:get("world.dt_s")
if cycles then
  scene:set("cycles", cycles)
else
  scene:set("world.duration_s", steps * dt)
  scene:set("sensors.segment_forces.rate_hz", 0)
end

local engines = {{label = "dem", set = {["contacts.dem.type"] = "dem"}},
                 {label = "lammps", set = {["contacts.dem.type"] = "lammps_bed"}}}
local sets = {}
for k, e in ipairs(engines) do sets[k] = e.set end
-- One at a time by default: the first pours and caches the bed the second
-- then loads. --jobs 2 runs both at once on a thread each (each pours the
-- same bed when it is not cached yet).
local jobs = o.jobs or 1
local processes = o.extra.processes and math.tointeger(tonumber(o.extra.processes))
if o.extra.processes and (not processes or processes < 1) then error("--processes needs a positive integer", 0) end
if processes and o.jobs and o.jobs > 1 then error("--processes runs the engines one after the other: leave out --jobs", 0) end
local rs
if processes then
  -- the dem run first: it pours and caches the bed that LAMMPS then loads
  local d = scincus.sweep(scene, {sets[1]}, {threads = processes, out = o.out .. "/runs/dem", check = false,
                                             quiet = o.quiet, series = not cycles})
  local l = scincus.sweep(scene, {sets[2]}, {threads = 1, ntasks = processes, out = o.out .. "/runs/lammps",
                                             check = false, quiet = o.quiet, series = not cycles})
  rs = {d[1], l[1]}
else
  rs = scincus.sweep(scene, sets, {jobs = jobs, threads = jobs > 1 and 1 or nil, out = o.out .. "/runs",
                                   check = false, quiet = o.quiet, series = not cycles})
end
for k, r in ipairs(rs) do
  if r.status ~= "ok" then error(engines[k].label .. " run " .. r.status .. ": " .. tostring(r.error), 0) end
end
local a, b = rs[1], rs[2]
print(string.format("%s: %s", spec.file, cycles and (cycles .. " cycles") or (steps .. " steps of " .. dt .. " s")))
print("dem engine:    " .. tostring(a.summary.dem_law))
print("lammps engine: " .. tostring(b.summary.dem_engine))

local rows = {}
if not cycles then
  local fa, fb = a.series.segment_forces, b.series.segment_forces
  local names = {}
  for name in pairs(fa) do if name ~= "t_s" then names[#names + 1] = name end end
  table.sort(names)
  local worst = 0
  for _, name in ipairs(names) do
    local xa, xb = fa[name], fb[name]
    local scale, diff, at = 0, 0, 0
    for i = 1, math.min(#xa, #xb) do
      scale = math.max(scale, math.abs(xa[i]))
      local d = math.abs(xb[i] - xa[i])
      if d > diff then diff, at = d, fa.t_s[i] end
    end
    local rel = scale > 0 and diff / scale or 0
    worst = math.max(worst, rel)
    rows[#rows + 1] = {force = name, max_abs_N = scale, max_difference_N = diff, relative = rel, at_t_s = at}
  end
  X.print_table({"force", "max_abs_N", "max_difference_N", "relative", "at_t_s"}, rows)
  print(string.format("largest difference over the window: %.3g of the force's magnitude", worst))
else
  local function add(what, x, y, se)
    rows[#rows + 1] = {quantity = what, dem = x, lammps = y, difference = y - x, cycle_se = se or 0 / 0}
  end
  add("forward_speed_m_s", X.num(a.summary, "forward_speed_m_s"), X.num(b.summary, "forward_speed_m_s"),
      X.num(a.summary, "forward_speed_se_m_s"))
  add("wave_efficiency", X.num(a.summary, "wave_efficiency"), X.num(b.summary, "wave_efficiency"),
      X.num(a.summary, "wave_efficiency_se"))
  local ta, tb = a.summary.joint_torque_amplitude_N_m or {}, b.summary.joint_torque_amplitude_N_m or {}
  for j = 1, math.min(#ta, #tb) do add("torque_fundamental_N_m_" .. j, ta[j], tb[j]) end
  X.print_table({"quantity", "dem", "lammps", "difference", "cycle_se"}, rows)
end

local f = assert(io.open(o.out .. "/engines_agree.csv", "w"))
local cols = cycles and {"quantity", "dem", "lammps", "difference", "cycle_se"}
             or {"force", "max_abs_N", "max_difference_N", "relative", "at_t_s"}
f:write(table.concat(cols, ",") .. "\n")
for _, r in ipairs(rows) do
  local cells = {}
  for k, c in ipairs(cols) do cells[k] = tostring(r[c]) end
  f:write(table.concat(cells, ",") .. "\n")
end
f:close()
print("written: " .. o.out .. "/engines_agree.csv")
