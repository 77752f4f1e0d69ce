-- docs/model.md §6.1 and §6.6: forward speed v_x against the oscillation frequency f
-- (0.25 to 1 Hz), subsurface and on the surface. The wave efficiency eta is
-- the slope of v_x in wavelengths per second (v_x / lambda) against f, given
-- with its standard error; each run's own eta = v_x / (f lambda) is listed too.
--
--   scincus script scripts/speed_vs_frequency.lua [--full] [--values 0.25,0.5,0.75,1]
-- Writes <out>/speed_vs_frequency.csv, .json (the fits), speed_vs_frequency.png
-- (v_x against f) and eta_fit.png (v_x / lambda against f with the fitted lines).
local X = require("experiment")

local o = X.parse{name = "speed_vs_frequency", values = {0.25, 0.5, 0.75, 1.0},
                  usage = "frequencies f in Hz (default 0.25,0.5,0.75,1)"}
local media = X.scenes(o, {
  {label = "subsurface", file = X.scene_file("subsurface_swim", o.full)},
  {label = "surface", file = X.scene_file("surface_swim", o.full)},
})

local colors = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"}
local rows, fits, speed_series, fit_series = {}, {}, {}, {}
for mi, m in ipairs(media) do
  local color = colors[(mi - 1) % #colors + 1]
  local scene = X.load(m.file, o)
  local sets = {}
  for k, f in ipairs(o.values) do sets[k] = {frequency_hz = f} end
  local results = X.sweep(scene, sets, o, m.label)
  local f_list, v_list, vw_list = {}, {}, {}
  for k, r in ipairs(results) do
    local f = o.values[k]
    local v = X.num(r.summary, "forward_speed_m_s")
    local lambda = X.num(r.summary, "wavelength_m")
    local row = {
      medium = m.label,
      frequency_hz = f,
      forward_speed_m_s = v,
      wavelength_m = lambda,
      speed_wavelengths_per_s = v / lambda,
      wave_efficiency = X.num(r.summary, "wave_efficiency"),
      body_lengths_per_cycle = X.num(r.summary, "body_lengths_per_cycle"),
      status = r.status,
    }
    rows[#rows + 1] = row
    f_list[k], v_list[k], vw_list[k] = f, v, row.speed_wavelengths_per_s
  end
  local fit = X.fit(f_list, vw_list)
  fits[m.label] = fit or {error = "fewer than two successful runs"}
  speed_series[#speed_series + 1] = {x = f_list, y = v_list, label = m.label, color = color}
  fit_series[#fit_series + 1] = {x = f_list, y = vw_list, label = m.label .. " runs", with = "points",
                                 color = color}
  if fit then
    local lo, hi = X.range(f_list)
    local line = X.fit_series(fit, 0, hi, string.format("%s fit: eta = %.3f +- %.3f", m.label, fit.slope,
                                                        fit.slope_se))
    line.color = color
    fit_series[#fit_series + 1] = line
  end
end

local columns = {"medium", "frequency_hz", "forward_speed_m_s", "wavelength_m", "speed_wavelengths_per_s",
                 "wave_efficiency", "body_lengths_per_cycle", "status"}
scincus.write_csv(o.out .. "/speed_vs_frequency.csv", {columns = columns, rows = rows})
scincus.write_json(o.out .. "/speed_vs_frequency.json", {fits = fits, rows = rows})
X.plot{file = o.out .. "/speed_vs_frequency.png", series = speed_series,
       title = "Forward speed against frequency" .. X.size_note(o, " (reduced scenes)"),
       xlabel = "oscillation frequency f (Hz)", ylabel = "forward speed v_x (m/s)", xmin = 0}
X.plot{file = o.out .. "/eta_fit.png", series = fit_series,
       title = "Wave efficiency: slope of v_x / lambda against f",
       xlabel = "oscillation frequency f (Hz)", ylabel = "v_x / lambda (wavelengths/s)", xmin = 0}

print()
X.print_table(columns, rows)
print()
for _, m in ipairs(media) do
  local fit = fits[m.label]
  if fit.slope then
    print(string.format("%-12s eta (slope of v_x/lambda against f) = %.4f +- %.4f (intercept %.4g 1/s, %d runs)",
                        m.label, fit.slope, fit.slope_se, fit.intercept, fit.n))
  else
    print(string.format("%-12s eta: %s", m.label, fit.error))
  end
end
