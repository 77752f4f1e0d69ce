-- The RFT law tried on a swim's own motion: for each interior segment of a
-- finished swim (DEM or RFT), at every sample of the measured cycles, the
-- medium's in-plane law (docs/model.md §7) is applied to the segment's
-- recorded kinematics (its centre's velocity along and across its axis and
-- its yaw rate, from sensor/segment_forces' series) and compared with the
-- force the bed put on it at that sample. A rod drag measures the law at one
-- steady speed and angle; this asks whether a swimming segment meets the same
-- law at the same local speed and angle.
--
--   scincus script scripts/rft_on_swim.lua RUN_DIR --medium FILE [--nodes K] [--max-lag-s S]
--     [--memory-m L1,L2,...] [--memory-s T1,T2,...] [--out FILE.json]
--
-- RUN_DIR: a run folder with summary.json, scene.resolved.yaml and
--   series/segment_forces.csv (with the kinematics columns) and
--   series/swim_summary.csv (com_z_m: the depth the law is scaled to).
-- --medium: an RFT medium file of the plane law (form maladen2009).
-- --nodes K: points along each segment's straight part (default 16): the
--   local velocity there is the centre's plus the yaw rate times the lever.
-- Interior segments only: the head's front and the tail's back are the caps'
-- law, not the straight part's. Prints, per segment, the mean force along
-- and the mean magnitude across, measured and from the law; the lag (up to
-- --max-lag-s, default 0.2 s) at which the law's force across best matches
-- the measured one (its correlation there and at no lag, and the measured
-- force's least-squares gain on the law's at that lag: a bed whose force
-- builds up over some travel lags the law, which has no memory); and across
-- all interior segments the force across by the angle psi of the centre's
-- velocity to the axis. --memory-m and --memory-s try a law with memory:
-- the law's force on each segment relaxed towards its local value over a
-- travel L of the segment's centre (m) or over a time T (s), a first-order
-- lag, dF = (F_law - F) (1 - exp(-ds / L)); for each L or T the measured force
-- across against the relaxed law's, over all interior segments at no lag
-- (correlation, gain, mean magnitudes). A bed whose force builds up over a
-- distance keeps the same best L at another frequency; one with a time scale
-- keeps T. --out writes the same as JSON.
local F = require("rft_fit")

local a = scincus.args
local run, medium_file, nodes, out_file, max_lag_s = nil, nil, 16, nil, 0.2
local memory = {}  -- {form = "distance" | "time", scale = L_m or T_s}
local function parse_scales(k, text, form)
  for word in text:gmatch("[^,]+") do
    local v = tonumber(word)
    if not v or v <= 0 then error(k .. ": " .. word .. " is not a positive number", 0) end
    memory[#memory + 1] = {form = form, scale = v}
  end
end
local i = 1
while i <= #a do
  local k = a[i]
  local function value()
    i = i + 1
    if a[i] == nil then error(k .. " needs a value", 0) end
    return a[i]
  end
  if k == "--medium" then
    medium_file = value()
  elseif k == "--nodes" then
    nodes = math.tointeger(tonumber(value()))
    if not nodes or nodes < 1 then error("--nodes needs a positive integer", 0) end
  elseif k == "--max-lag-s" then
    max_lag_s = tonumber(value())
    if not max_lag_s or max_lag_s < 0 then error("--max-lag-s needs a number >= 0", 0) end
  elseif k == "--memory-m" then
    parse_scales(k, value(), "distance")
  elseif k == "--memory-s" then
    parse_scales(k, value(), "time")
  elseif k == "--out" then
    out_file = value()
  elseif k == "--help" or k == "-h" then
    print("usage: scincus script scripts/rft_on_swim.lua RUN_DIR --medium FILE [--nodes K] [--max-lag-s S] "
          .. "[--memory-m L1,L2,...] [--memory-s T1,T2,...] [--out FILE.json]")
    return
  elseif k:sub(1, 2) == "--" then
    error("unknown option " .. k, 0)
  elseif run then
    error("one run folder only (got " .. run .. " and " .. k .. ")", 0)
  else
    run = k
  end
  i = i + 1
end
if not run then error("give the run folder (usage: rft_on_swim.lua RUN_DIR --medium FILE)", 0) end
if not medium_file then error("give --medium FILE (an RFT medium of the plane law)", 0) end

local function read_text(path)
  local f, err = io.open(path, "r")
  if not f then error("cannot read " .. path .. ": " .. tostring(err), 0) end
  local t = f:read("a")
  f:close()
  return t
end

-- The law: the medium's plane coefficients and the depth they hold at.
local medium = scincus.parse_yaml(read_text(medium_file))
local plane = medium.plane
if type(plane) ~= "table" then error(medium_file .. ": no `plane` law", 0) end
if plane.form ~= nil and plane.form ~= "maladen2009" then
  error(medium_file .. ": plane.form " .. tostring(plane.form) .. ": only maladen2009 is read here", 0)
end
local law = {C_S = tonumber(plane.C_S_N_m), C_F = tonumber(plane.C_F_N_m), C_L = tonumber(plane.C_L_N_m),
             gamma = tonumber(plane.gamma)}
for _, key in ipairs({"C_S", "C_F", "C_L", "gamma"}) do
  if not law[key] then error(medium_file .. ": plane." .. key .. " missing or not a number", 0) end
end
local reference_depth = tonumber(plane.reference_depth_m) or 0

-- The robot and where its measured cycles are.
local summary = scincus.read_json(run .. "/summary.json")
local scene = scincus.parse_yaml(read_text(run .. "/scene.resolved.yaml"))
local robot = scene.robot or {}
local n = math.tointeger(tonumber(robot.segments))
local length_m = tonumber(robot.length_m)
if not n or not length_m then error(run .. "/scene.resolved.yaml: robot.segments or robot.length_m missing", 0) end
if n < 3 then error("the robot has " .. n .. " segments: no interior segment to compare", 0) end
local straight_m = length_m / n
local cycles, freq = tonumber(summary.measured_cycles), tonumber(summary.gait_frequency_hz)
local t_end = tonumber(summary.sim_time_s)
if not (cycles and cycles > 0 and freq and t_end) then
  error(run .. "/summary.json: no measured cycles (measured_cycles, gait_frequency_hz, sim_time_s)", 0)
end
local t_from = t_end - cycles / freq

local series = scincus.read_csv(run .. "/series/segment_forces.csv")
if not series["v_along_m_s_1"] then
  error(run .. "/series/segment_forces.csv has no kinematics columns (v_along_m_s_<j>): "
        .. "run it again with this version's sensor/segment_forces", 0)
end

-- Depth: the law's forces scale with the segment's centre depth (the rft
-- plugin's default, depth_scaling linear) when the medium gives its own.
local depth_factor, depth_m = 1.0, nil
do
  local surface_z = tonumber(summary.bed_surface_z_m)
  if not surface_z and type(scene.contacts) == "table" and type(scene.contacts.rft) == "table" then
    surface_z = tonumber(scene.contacts.rft.surface_z_m)
  end
  local ok, swim = pcall(scincus.read_csv, run .. "/series/swim_summary.csv")
  if surface_z and ok and swim.com_z_m and reference_depth > 0 then
    local sum, count = 0, 0
    for k = 1, #swim.t_s do
      local t = tonumber(swim.t_s[k])
      if t >= t_from - 1e-9 then sum, count = sum + tonumber(swim.com_z_m[k]), count + 1 end
    end
    if count > 0 then
      depth_m = surface_z - sum / count
      depth_factor = depth_m / reference_depth
    end
  end
end

-- The law's force on one segment (N, along and across its axis, in its
-- frame): the straight part cut into `nodes` elements, each at its own velocity.
local function law_force(v_along, v_across, yaw_rate)
  local fa, fc = 0, 0
  local ds = straight_m / nodes
  for k = 1, nodes do
    local s = -0.5 * straight_m + (k - 0.5) * ds
    local va, vc = v_along, v_across + yaw_rate * s
    local speed = math.sqrt(va * va + vc * vc)
    if speed > 1e-9 then
      local psi = math.deg(math.atan(math.abs(vc), math.abs(va)))
      local par, perp = F.law(law, psi)
      fa = fa - (va >= 0 and 1 or -1) * par * ds
      fc = fc - (vc >= 0 and 1 or -1) * perp * ds
    end
  end
  return fa * depth_factor, fc * depth_factor
end

-- The correlation of two series and the least-squares gain of the first on
-- the second, from their sums of products (a.b, a.a, b.b).
local function correlation_and_gain(num, m2, l2)
  if m2 <= 0 or l2 <= 0 then return 0, 0 end
  return num / math.sqrt(m2 * l2), num / l2
end

-- The lag (in samples, measured behind the law when > 0) at which the
-- measured series best correlates with the law's, within +-max_lag samples.
local function best_lag(measured, from_law, max_lag)
  local function at(lag)
    local num, m2, l2 = 0, 0, 0
    for k = math.max(1, 1 + lag), math.min(#measured, #measured + lag) do
      local a, b = measured[k], from_law[k - lag]
      num, m2, l2 = num + a * b, m2 + a * a, l2 + b * b
    end
    return correlation_and_gain(num, m2, l2)
  end
  local best, best_corr, best_gain = 0, at(0)
  local corr0 = best_corr
  for lag = -max_lag, max_lag do
    local c, g = at(lag)
    if c > best_corr then best, best_corr, best_gain = lag, c, g end
  end
  return best, best_corr, best_gain, corr0
end

local bins_deg = {0, 15, 30, 45, 60, 75, 90}
local per_segment, by_psi, series_of = {}, {}, {}
for b = 1, #bins_deg - 1 do by_psi[b] = {count = 0, measured = 0, law = 0} end
local samples = 0
for j = 2, n - 1 do
  local col = function(name) return series[name .. "_" .. j] end
  local along, across = col("along_N"), col("across_N")
  local va, vc, w = col("v_along_m_s"), col("v_across_m_s"), col("yaw_rate_rad_s")
  local acc = {segment = j, samples = 0, along_N = 0, law_along_N = 0, across_abs_N = 0, law_across_abs_N = 0}
  local measured_across, law_across, times, speeds = {}, {}, {}, {}
  for k = 1, #series.t_s do
    local t = tonumber(series.t_s[k])
    if t >= t_from - 1e-9 and t <= t_end + 1e-9 then
      local fa, fc = law_force(tonumber(va[k]), tonumber(vc[k]), tonumber(w[k]))
      local ma, mc = tonumber(along[k]), tonumber(across[k])
      acc.samples = acc.samples + 1
      measured_across[acc.samples], law_across[acc.samples], times[acc.samples] = mc, fc, t
      speeds[acc.samples] = math.sqrt(tonumber(va[k]) ^ 2 + tonumber(vc[k]) ^ 2)
      acc.along_N, acc.law_along_N = acc.along_N + ma, acc.law_along_N + fa
      acc.across_abs_N, acc.law_across_abs_N = acc.across_abs_N + math.abs(mc), acc.law_across_abs_N + math.abs(fc)
      local psi = math.deg(math.atan(math.abs(tonumber(vc[k])), math.abs(tonumber(va[k]))))
      for b = 1, #bins_deg - 1 do
        if psi >= bins_deg[b] and (psi < bins_deg[b + 1] or b == #bins_deg - 1) then
          local e = by_psi[b]
          e.count, e.measured, e.law = e.count + 1, e.measured + math.abs(mc), e.law + math.abs(fc)
          break
        end
      end
    end
  end
  if acc.samples == 0 then error(run .. ": no segment_forces sample in the measured cycles", 0) end
  for _, key in ipairs({"along_N", "law_along_N", "across_abs_N", "law_across_abs_N"}) do
    acc[key] = acc[key] / acc.samples
  end
  local sample_s = acc.samples > 1 and (times[acc.samples] - times[1]) / (acc.samples - 1) or 0
  local max_lag = sample_s > 0 and math.floor(max_lag_s / sample_s + 0.5) or 0
  local lag, corr, gain, corr0 = best_lag(measured_across, law_across, max_lag)
  acc.lag_s, acc.correlation_at_lag, acc.gain_at_lag, acc.correlation_no_lag = lag * sample_s, corr, gain, corr0
  samples = acc.samples
  per_segment[#per_segment + 1] = acc
  series_of[#series_of + 1] = {measured = measured_across, law = law_across, times = times, speeds = speeds}
end

-- The law with memory: each segment's force across relaxed towards the law's
-- over a travel (or a time), from the first sample of the window on (where it
-- starts at the law's own value), pooled over the interior segments.
local function relaxed(s, m)
  local out, f = {}, s.law[1]
  out[1] = f
  for k = 2, #s.law do
    local dt = s.times[k] - s.times[k - 1]
    local step = m.form == "distance" and 0.5 * (s.speeds[k] + s.speeds[k - 1]) * dt or dt
    f = f + (s.law[k] - f) * (1 - math.exp(-step / m.scale))
    out[k] = f
  end
  return out
end
local memory_rows = {}
for _, m in ipairs(memory) do
  local num, m2, l2, mabs, labs, count = 0, 0, 0, 0, 0, 0
  for _, s in ipairs(series_of) do
    local law_m = relaxed(s, m)
    for k = 1, #law_m do
      local a, b = s.measured[k], law_m[k]
      num, m2, l2 = num + a * b, m2 + a * a, l2 + b * b
      mabs, labs, count = mabs + math.abs(a), labs + math.abs(b), count + 1
    end
  end
  local correlation, gain = correlation_and_gain(num, m2, l2)
  memory_rows[#memory_rows + 1] = {form = m.form, scale = m.scale, correlation = correlation, gain = gain,
                                   across_abs_N = mabs / count, law_across_abs_N = labs / count}
end

local total = {along_N = 0, law_along_N = 0, across_abs_N = 0, law_across_abs_N = 0}
for _, r in ipairs(per_segment) do
  for key in pairs(total) do total[key] = total[key] + r[key] end
end

print(string.format("%s: %d interior segments, %d samples each over t = %.4g..%.4g s; law %s "
                    .. "(C_S %.4g, C_F %.4g, C_L %.4g N/m, gamma %.4g) on %d nodes of %.4g m; depth factor %.4g%s",
                    run, #per_segment, samples, t_from, t_end, medium_file, law.C_S, law.C_F, law.C_L, law.gamma,
                    nodes, straight_m, depth_factor,
                    depth_m and string.format(" (centre %.4g m deep, the law's %.4g m)", depth_m, reference_depth)
                      or " (depth not known: unscaled)"))
print("segment  along_N  law_along_N  across_abs_N  law_across_abs_N  measured/law across  "
      .. "lag_s  corr(lag)  corr(0)  gain(lag)")
for _, r in ipairs(per_segment) do
  print(string.format("%7d  %7.4f  %11.4f  %12.4f  %16.4f  %19.3f  %5.3f  %9.3f  %7.3f  %9.3f", r.segment, r.along_N,
                      r.law_along_N, r.across_abs_N, r.law_across_abs_N, r.across_abs_N / r.law_across_abs_N,
                      r.lag_s, r.correlation_at_lag, r.correlation_no_lag, r.gain_at_lag))
end
print(string.format("  total  %7.4f  %11.4f  %12.4f  %16.4f  %8.3f", total.along_N, total.law_along_N,
                    total.across_abs_N, total.law_across_abs_N, total.across_abs_N / total.law_across_abs_N))
print("psi of the centre's velocity (deg)  samples  |across| measured (N)  from the law (N)  measured/law")
local bins = {}
for b = 1, #bins_deg - 1 do
  local e = by_psi[b]
  local row = {from_deg = bins_deg[b], to_deg = bins_deg[b + 1], samples = e.count}
  if e.count > 0 then
    row.across_abs_N, row.law_across_abs_N = e.measured / e.count, e.law / e.count
    print(string.format("%14g-%-19g  %7d  %21.4f  %16.4f  %12.3f", row.from_deg, row.to_deg, e.count, row.across_abs_N,
                        row.law_across_abs_N, row.across_abs_N / row.law_across_abs_N))
  end
  bins[#bins + 1] = row
end
if #memory_rows > 0 then
  print("law with memory (force across, all interior segments, no lag): relaxed over  correlation  gain  "
        .. "|across| measured (N)  relaxed law (N)")
  for _, r in ipairs(memory_rows) do
    print(string.format("%27s  %11.3f  %4.3f  %21.4f  %15.4f",
                        r.form == "distance" and string.format("%.4g m of travel", r.scale)
                          or string.format("%.4g s", r.scale),
                        r.correlation, r.gain, r.across_abs_N, r.law_across_abs_N))
  end
end
if out_file then
  scincus.write_json(out_file, {run = run, medium = medium_file, nodes = nodes, depth_factor = depth_factor,
                                max_lag_s = max_lag_s,
                                window_s = {t_from, t_end}, segments = per_segment, total = total, by_psi = bins,
                                memory = memory_rows})
end
