-- RFT against DEM (docs/model.md §7): the wave efficiency eta the quasi-static RFT
-- predicts with the DEM-calibrated medium, against the segment count N (5 to
-- 48 and the smooth limit) and against the frequency, beside the DEM runs.
--
--   scincus script scripts/rft_vs_dem.lua [--full] [--values 5,7,10,15,24,48] [--frequencies 0.25,0.5,0.75,1]
--       [--medium media/study_beads_rft.yaml] [--dem run|skip] [--dem-csv FILE] [--out DIR] [--jobs N]
--
-- RFT: scenes/prediction_rft.yaml (the `rft_prediction` sensor; milliseconds
-- a body). DEM: by default the reduced subsurface scene
-- (scenes/subsurface_swim_reduced.yaml; --full: subsurface_swim.yaml) is run
-- for each N at f = 0.5 Hz and for each frequency at N = 7 (--dem skip: none);
-- --dem-csv reads DEM results that exist instead (a CSV with `segments` or
-- `frequency_hz` and `wave_efficiency` columns, as segments_sweep.lua and
-- speed_vs_frequency.lua write). Granular RFT is rate independent: its eta
-- does not depend on f, so the frequency table shows how far the DEM's
-- inertia and rate effects take it from the quasi-static limit.
-- Writes <out>/rft_vs_dem_segments.csv, rft_vs_dem_frequency.csv and .png.
local X = require("experiment")

local o = X.parse{name = "rft_vs_dem", values = {5, 7, 10, 15, 24, 48},
                  usage = "segment counts N (default 5,7,10,15,24,48; the smooth limit is added)",
                  options = {frequencies = "frequencies for the frequency table (default 0.25,0.5,0.75,1)",
                             medium = "RFT medium file (default media/study_beads_rft.yaml)",
                             dem = "run (default) or skip the DEM runs",
                             ["dem-csv"] = "DEM results to compare with instead of running DEM",
                             ["smooth-segments"] = "segments standing for the smooth body (default 240)"}}
local root = scincus.script_dir .. "/.."
local medium = o.extra.medium or "media/study_beads_rft.yaml"
local freqs = o.extra.frequencies and X.numbers(o.extra.frequencies) or {0.25, 0.5, 0.75, 1.0}
local smooth_n = math.tointeger(tonumber(o.extra["smooth-segments"] or "240"))
local dem_mode = o.extra.dem or "run"
if dem_mode ~= "run" and dem_mode ~= "skip" then error("--dem must be run or skip", 0) end

-- ---------------------------------------------------------------- RFT
local pred = X.load(root .. "/scenes/prediction_rft.yaml", o)
pred:set("sensors.rft_prediction.medium", medium)
local rft_sets = {}
for k, n in ipairs(o.values) do
  local count = math.tointeger(n)
  if not count or count < 2 or count > 48 then error("segment counts are integers 2..48, got " .. n, 0) end
  rft_sets[k] = {segments = count}
end
rft_sets[#rft_sets + 1] = {segments = 48, qs_segments = smooth_n}
for _, f in ipairs(freqs) do rft_sets[#rft_sets + 1] = {segments = 7, frequency_hz = f} end
local rft = X.sweep(pred, rft_sets, o, "rft")

-- ---------------------------------------------------------------- DEM
local dem_by_n, dem_by_f = {}, {}
local dem_note = "none"
if o.extra["dem-csv"] then
  -- read_csv gives {column = {values...}}.
  local t = scincus.read_csv(o.extra["dem-csv"])
  local eta = t.wave_efficiency
  if not eta then error(o.extra["dem-csv"] .. " has no wave_efficiency column", 0) end
  for i = 1, #eta do
    local e = tonumber(eta[i])
    if t.segments and e then dem_by_n[math.tointeger(tonumber(t.segments[i]))] = e
    elseif t.frequency_hz and e then dem_by_f[tonumber(t.frequency_hz[i])] = e end
  end
  dem_note = o.extra["dem-csv"]
elseif dem_mode == "run" then
  local file = X.scene_file("subsurface_swim", o.full)
  if o.scenes then file = o.scenes[1] end
  if not scincus.exists(file) then
    io.stderr:write("warning: no DEM scene " .. file .. ": RFT only (or give --dem-csv)\n")
  else
    local dem = X.load(file, o)
    local sets = {}
    for k, n in ipairs(o.values) do sets[k] = {segments = math.tointeger(n)} end
    local nn = #sets
    for _, f in ipairs(freqs) do sets[#sets + 1] = {segments = 7, frequency_hz = f} end
    local rs = X.sweep(dem, sets, o, "dem")
    for k, r in ipairs(rs) do
      local eta = X.num(r.summary, "wave_efficiency")
      if k <= nn then dem_by_n[sets[k].segments] = eta else dem_by_f[sets[k].frequency_hz] = eta end
    end
    dem_note = file
  end
end

-- ---------------------------------------------------------------- tables
local seg_rows, freq_rows = {}, {}
for k, set in ipairs(rft_sets) do
  local s = rft[k].summary
  local row = {eta_rft = X.num(s, "rft_wave_efficiency"), speed_rft_m_s = X.num(s, "rft_forward_speed_m_s"),
               blc_rft = X.num(s, "rft_body_lengths_per_cycle"), beta0_rad = X.num(s, "rft_amplitude_rad"),
               solve_ms = 1e3 * X.num(s, "rft_solve_wall_s")}
  if set.frequency_hz then
    row.frequency_hz = set.frequency_hz
    row.eta_dem = dem_by_f[set.frequency_hz] or X.nan
    freq_rows[#freq_rows + 1] = row
  else
    row.segments = set.qs_segments or set.segments
    row.body = set.qs_segments and "smooth" or "chain"
    row.eta_dem = set.qs_segments and X.nan or (dem_by_n[set.segments] or X.nan)
    seg_rows[#seg_rows + 1] = row
  end
end
local seg_cols = {"segments", "body", "beta0_rad", "eta_rft", "eta_dem", "speed_rft_m_s", "blc_rft", "solve_ms"}
local freq_cols = {"frequency_hz", "eta_rft", "eta_dem", "speed_rft_m_s"}
scincus.write_csv(o.out .. "/rft_vs_dem_segments.csv", {columns = seg_cols, rows = seg_rows})
scincus.write_csv(o.out .. "/rft_vs_dem_frequency.csv", {columns = freq_cols, rows = freq_rows})

local xs, ys, xd, yd = {}, {}, {}, {}
for _, r in ipairs(seg_rows) do
  if r.body == "chain" then
    xs[#xs + 1], ys[#ys + 1] = r.segments, r.eta_rft
    xd[#xd + 1], yd[#yd + 1] = r.segments, r.eta_dem
  end
end
local smooth_eta = seg_rows[#seg_rows].eta_rft
local lo, hi = X.range(xs)
X.plot{file = o.out .. "/rft_vs_dem_segments.png",
       series = {{x = xs, y = ys, label = "RFT (quasi-static, " .. medium .. ")", with = "linespoints"},
                 {x = {lo, hi}, y = {smooth_eta, smooth_eta}, label = "RFT smooth body", with = "lines"},
                 {x = xd, y = yd, label = "DEM (" .. dem_note .. ")", with = "points"}},
       title = "Wave efficiency against the segment count (A/lambda 0.2, xi 1)",
       xlabel = "number of segments N", ylabel = "wave efficiency eta = v_x / v_w"}
local xf, yf, xfd, yfd = {}, {}, {}, {}
for _, r in ipairs(freq_rows) do
  xf[#xf + 1], yf[#yf + 1] = r.frequency_hz, r.eta_rft
  xfd[#xfd + 1], yfd[#yfd + 1] = r.frequency_hz, r.eta_dem
end
X.plot{file = o.out .. "/rft_vs_dem_frequency.png",
       series = {{x = xf, y = yf, label = "RFT (rate independent)", with = "linespoints"},
                 {x = xfd, y = yfd, label = "DEM (" .. dem_note .. ")", with = "points"}},
       title = "Wave efficiency against frequency, N = 7", xlabel = "f (Hz)", ylabel = "wave efficiency eta"}

print()
print("medium: " .. medium .. "; DEM: " .. dem_note)
X.print_table(seg_cols, seg_rows)
print()
X.print_table(freq_cols, freq_rows)
