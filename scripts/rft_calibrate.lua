-- Calibrates the in-plane RFT law from a drag experiment (docs/model.md §7): the
-- rod of scenes/rod_drag*.yaml is dragged at psi = 0..90 deg, the drag per
-- unit length along and across its axis (F_par, F_perp) is fitted with the
-- law of Maladen et al. (2009) (scripts/rft_fit.lua), and a medium file the
-- `rft` plugin reads is written. The 3D-RFT scale factor zeta is
-- cross-calibrated from the same drag: the least-squares ratio of the
-- measured forces to the 3D RFT's (generic coefficients, zeta = 1) for the
-- same rod at the same depth.
--
--   scincus script scripts/rft_calibrate.lua [--full] [--values 0,15,30,45,60,75,90]
--       [--source dem|rft|surface] [--drag rod|straight] [--medium FILE] [--medium-out FILE] [--name NAME]
--       [--out DIR] [--jobs N] [--refit DIR]
--
-- --drag rod (default): the lone rod's drag per unit of its RFT length (the
--   straight part plus its two end caps). --drag straight (DEM only): the
--   drag on the straight part alone (the bed's force on the end caps taken
--   out), per unit of the straight length: what a segment of a chain, its
--   ends joined to its neighbours', meets. The medium written then has the
--   end caps' own law too (`caps`: the bed's force on the leading and on the
--   trailing cap, per unit of one cap's length), for a chain's free head and
--   tail, when the angles run from 0 to 90 deg.
--
-- --source dem (default): the DEM bed (scenes/rod_drag_reduced.yaml, or
--   scenes/rod_drag.yaml with --full).
-- --source rft: the rod in the RFT medium --medium (plane law;
--   scenes/rod_drag_rft.yaml): the fit must return that medium's coefficients
--   (a consistency check of the whole chain).
-- --source surface: the rod in the 3D RFT of --medium (default
--   media/generic_li2013.yaml): the in-plane law the 3D RFT implies.
-- --refit DIR: no drag is run; the fit is made from an earlier call's runs
--   (DIR/runs_<source>/run_NNN, in --values order, each checked to have been
--   dragged at its angle), e.g. to refit with another --drag.
-- --set KEY=VALUE goes to every drag; the 3D-RFT runs for zeta take the keys
--   their scene has (rod_drag_rft.yaml) and leave the DEM bed's own.
-- Writes <out>/rft_calibrate.csv, <out>/rft_calibrate.png and the medium file
-- (--medium-out, default <out>/rft_medium.yaml).
local X = require("experiment")
local F = require("rft_fit")

local o = X.parse{name = "rft_calibrate", values = {0, 15, 30, 45, 60, 75, 90},
                  usage = "drag angles psi in degrees (default 0,15,30,45,60,75,90)",
                  options = {source = "dem (default), rft or surface",
                             medium = "medium file for --source rft|surface",
                             ["medium-out"] = "medium file to write (default <out>/rft_medium.yaml)",
                             name = "name of the medium written (default study_beads)",
                             ["add-csv"] = "earlier rft_calibrate.csv whose angles join the fit (angles not run now)",
                             drag = "rod (default: the lone rod, end caps included) or straight (its straight part, DEM)",
                             refit = "earlier output folder whose runs are fitted instead of running the drags"}}
local source = o.extra.source or "dem"
if source ~= "dem" and source ~= "rft" and source ~= "surface" then
  error("--source must be dem, rft or surface, got '" .. source .. "'", 0)
end
local drag = o.extra.drag or "rod"
if drag ~= "rod" and drag ~= "straight" then error("--drag must be rod or straight, got '" .. drag .. "'", 0) end
if drag == "straight" and source ~= "dem" then error("--drag straight needs --source dem (the bed splits off the caps)", 0) end
local par_key = drag == "straight" and "drag_par_straight_N_m" or "drag_par_N_m"
local perp_key = drag == "straight" and "drag_perp_straight_N_m" or "drag_perp_N_m"
local root = scincus.script_dir .. "/.."
local rft_scene_file = root .. "/scenes/rod_drag_rft.yaml"
local scene_file
if source == "dem" then
  scene_file = X.scene_file("rod_drag", o.full)
else
  scene_file = rft_scene_file
end
if o.scenes then scene_file = o.scenes[1] end
local scene = X.load(scene_file, o)
local medium_in = o.extra.medium
if source ~= "dem" then
  medium_in = medium_in or (source == "surface" and "media/generic_li2013.yaml" or "media/study_beads_rft.yaml")
  scene:set("contacts.rft.medium", medium_in)
  scene:set("contacts.rft.law", source == "surface" and "surface" or "plane")
end

local function param(s, name)
  local v = tonumber(s:get(name))
  if not v then error("scene " .. scene_file .. " has no numeric parameter '" .. name .. "'", 0) end
  return v
end
-- Depth of the rod's centre below the surface: what the coefficients refer to.
local reference_depth = param(scene, "top_depth_m") + 0.5 * param(scene, "height_m")

-- The 3D-RFT rod for zeta, loaded before any drag runs so that a bad --set
-- fails now: it takes the --set keys its scene has, the DEM bed's are not its.
local function load_zeta_scene()
  local s3 = scincus.load(rft_scene_file)
  for _, kv in ipairs(o.sets) do
    local ok = pcall(function() return s3:get(kv[1]) end)
    if ok then s3:set(kv[1], kv[2]) end
  end
  s3:set("contacts.rft.medium", "media/generic_li2013.yaml")
  s3:set("contacts.rft.law", "surface")
  for _, name in ipairs({"top_depth_m", "height_m", "speed_m_s", "travel_m"}) do
    local ok, v = pcall(function() return scene:get(name) end)
    if ok and tonumber(v) then s3:set(name, v) end
  end
  return s3
end
local zeta_scene = load_zeta_scene()

local sets = {}
for k, psi in ipairs(o.values) do sets[k] = {psi_deg = psi} end
local results
if o.extra.refit then
  -- An earlier call's runs, one per angle in --values order.
  results = {}
  for k, set in ipairs(sets) do
    local dir = string.format("%s/runs_%s/run_%03d", o.extra.refit, source, k)
    local ok, summary = pcall(scincus.read_json, dir .. "/summary.json")
    if not ok then error("--refit: " .. dir .. ": no summary.json (" .. tostring(summary) .. ")", 0) end
    local psi = tonumber(summary.drag_psi_deg)
    if not psi or math.abs(psi - set.psi_deg) > 0.01 then
      error(string.format("--refit: %s was dragged at psi %s deg, --values says %g", dir,
                          psi and string.format("%g", psi) or "(none)", set.psi_deg), 0)
    end
    results[k] = {summary = summary, status = "ok"}
  end
else
  results = X.sweep(scene, sets, o, "runs_" .. source)
end

local rows, data = {}, {psi_deg = {}, f_par = {}, f_perp = {}}
for k, r in ipairs(results) do
  local row = {
    psi_deg = sets[k].psi_deg,
    drag_along_N = X.num(r.summary, "drag_along_N"),
    drag_across_N = X.num(r.summary, "drag_across_N"),
    lift_N = X.num(r.summary, "drag_lift_N"),
    f_par_N_m = X.num(r.summary, par_key),
    f_perp_N_m = X.num(r.summary, perp_key),
    rod_par_N_m = X.num(r.summary, "drag_par_N_m"),
    rod_perp_N_m = X.num(r.summary, "drag_perp_N_m"),
    f_par_sd_N_m = X.num(r.summary, "drag_par_sd_N_m"),
    f_perp_sd_N_m = X.num(r.summary, "drag_perp_sd_N_m"),
    leading_cap_par_N_m = X.num(r.summary, "drag_par_leading_cap_N_m"),
    trailing_cap_par_N_m = X.num(r.summary, "drag_par_trailing_cap_N_m"),
    cap_perp_N_m = X.num(r.summary, "drag_perp_cap_N_m"),
    status = r.status,
  }
  rows[k] = row
  if X.finite(row.f_par_N_m) and X.finite(row.f_perp_N_m) then
    local i = #data.psi_deg + 1
    data.psi_deg[i], data.f_par[i], data.f_perp[i] = row.psi_deg, row.f_par_N_m, row.f_perp_N_m
  end
end
if o.extra["add-csv"] then
  -- Drag measured earlier (same scene and settings): angles not run now join.
  local t = scincus.read_csv(o.extra["add-csv"])
  if not (t.psi_deg and t.f_par_N_m and t.f_perp_N_m) then
    error(o.extra["add-csv"] .. " lacks psi_deg, f_par_N_m or f_perp_N_m", 0)
  end
  for i = 1, #t.psi_deg do
    local psi, par, perp = tonumber(t.psi_deg[i]), tonumber(t.f_par_N_m[i]), tonumber(t.f_perp_N_m[i])
    local seen = false
    for _, p in ipairs(data.psi_deg) do seen = seen or p == psi end
    if psi and X.finite(par) and X.finite(perp) and not seen then
      local k = #data.psi_deg + 1
      data.psi_deg[k], data.f_par[k], data.f_perp[k] = psi, par, perp
      -- the caps' columns, when that file has them (an rft_calibrate.csv does)
      local cap = function(name) return t[name] and tonumber(t[name][i]) or nil end
      rows[#rows + 1] = {psi_deg = psi, f_par_N_m = par, f_perp_N_m = perp,
                         leading_cap_par_N_m = cap("leading_cap_par_N_m"),
                         trailing_cap_par_N_m = cap("trailing_cap_par_N_m"), cap_perp_N_m = cap("cap_perp_N_m"),
                         status = "from " .. o.extra["add-csv"]}
      sets[#sets + 1] = {psi_deg = psi}
    end
  end
  table.sort(rows, function(a, b) return a.psi_deg < b.psi_deg end)
  local order = {}
  for k, r in ipairs(rows) do order[k] = {psi_deg = r.psi_deg} end
  sets = order
  local d = {psi_deg = {}, f_par = {}, f_perp = {}}
  for _, r in ipairs(rows) do
    if X.finite(r.f_par_N_m) and X.finite(r.f_perp_N_m) then
      d.psi_deg[#d.psi_deg + 1], d.f_par[#d.f_par + 1], d.f_perp[#d.f_perp + 1] = r.psi_deg, r.f_par_N_m, r.f_perp_N_m
    end
  end
  data = d
end
if #data.psi_deg < 3 then error("fewer than 3 drag runs succeeded: nothing to fit (see the warnings above)", 0) end

local fit = F.fit(data)
for _, row in ipairs(rows) do
  row.fit_par_N_m, row.fit_perp_N_m = F.law(fit, row.psi_deg)
end

-- zeta: the 3D RFT (generic, zeta = 1) for the same rod, same angles.
local zeta, zeta_note = nil, nil
do
  local s3 = zeta_scene
  local r3 = X.sweep(s3, sets, o, "runs_surface_zeta1")
  local num_, den = 0, 0
  for k, r in ipairs(r3) do
    local p3, n3 = X.num(r.summary, "drag_par_N_m"), X.num(r.summary, "drag_perp_N_m")
    rows[k].li2013_par_N_m, rows[k].li2013_perp_N_m = p3, n3
    local pm, nm = rows[k].f_par_N_m, rows[k].f_perp_N_m
    if X.finite(p3) and X.finite(n3) and X.finite(pm) and X.finite(nm) then
      num_ = num_ + p3 * pm + n3 * nm
      den = den + p3 * p3 + n3 * n3
    end
  end
  if den > 0 then
    zeta = num_ / den
    zeta_note = string.format("cross-calibrated: least-squares ratio of the %s drag to the 3D RFT's (generic, zeta = 1) "
                              .. "for the same rod at the same depth, psi = %s deg", source,
                              table.concat(data.psi_deg, ","))
  end
end

-- The caps' own law: every angle from 0 to 90 deg measured (rows in psi order).
local caps = nil
if drag == "straight" then
  local measured = {}
  for _, r in ipairs(rows) do
    if X.finite(r.leading_cap_par_N_m) and X.finite(r.trailing_cap_par_N_m) and X.finite(r.cap_perp_N_m) then
      measured[#measured + 1] = r
    end
  end
  table.sort(measured, function(a, b) return a.psi_deg < b.psi_deg end)
  local c = {psi_deg = {}, leading_f_par = {}, trailing_f_par = {}, f_perp = {}}
  for k, r in ipairs(measured) do
    c.psi_deg[k], c.leading_f_par[k], c.trailing_f_par[k], c.f_perp[k] =
      r.psi_deg, r.leading_cap_par_N_m, r.trailing_cap_par_N_m, r.cap_perp_N_m
  end
  if #c.psi_deg >= 2 and c.psi_deg[1] == 0 and c.psi_deg[#c.psi_deg] == 90 then
    c.source = "DEM drag of the lone rod's two end caps, " .. scene_file:match("([^/]+)$")
               .. ", per unit of one cap's length (w/2)"
    caps = c
  else
    print("rft_calibrate: no caps law written (it needs the caps' forces at angles from 0 to 90 deg)")
  end
end

local travel_ok, travel_m = pcall(function() return scene:get("travel_m") end)
local medium_out = o.extra["medium-out"] or (o.out .. "/rft_medium.yaml")
local what = source == "dem" and ("DEM drag" .. (drag == "straight" and " of the straight part" or "") .. ", "
                                  .. scene_file:match("([^/]+)$"))
             or (source .. " drag of medium " .. medium_in)
F.write_medium(medium_out, {
  name = o.extra.name or "study_beads",
  description = "in-plane RFT law fitted to the " .. what .. " by scripts/rft_calibrate.lua",
  comments = {"Written by scripts/rft_calibrate.lua (" .. os.date("!%Y-%m-%d %H:%M UTC") .. ") from " .. what .. ".",
              string.format("Rod: %s; centre %.4g m below the surface; speed %s m/s; dragged %s m.",
                            "one robot segment (scenes/rod_drag*.yaml)", reference_depth, scene:get("speed_m_s"),
                            travel_ok and tostring(travel_m) or "(the scene's duration times the speed)")},
  plane = {C_S = fit.C_S, C_F = fit.C_F, C_L = fit.C_L, gamma = fit.gamma, reference_depth_m = reference_depth,
           rms = fit.rms, source = what .. "; fit form of Maladen et al. (2009)"},
  surface = zeta and {zeta = zeta, source = zeta_note} or nil,
  caps = caps,
  measured = {psi_deg = data.psi_deg, f_par = data.f_par, f_perp = data.f_perp},
})

local columns = {"psi_deg", "drag_along_N", "drag_across_N", "lift_N", "f_par_N_m", "f_perp_N_m", "rod_par_N_m",
                 "rod_perp_N_m", "f_par_sd_N_m",
                 "f_perp_sd_N_m", "fit_par_N_m", "fit_perp_N_m", "li2013_par_N_m", "li2013_perp_N_m",
                 "leading_cap_par_N_m", "trailing_cap_par_N_m", "cap_perp_N_m", "status"}
scincus.write_csv(o.out .. "/rft_calibrate.csv", {columns = columns, rows = rows})
scincus.write_json(o.out .. "/rft_calibrate.json", {source = source, scene = scene_file, fit = fit, zeta = zeta,
                                                   reference_depth_m = reference_depth, medium = medium_out})

-- Figure: measured points and the fitted law.
local fx, fpar, fperp = {}, {}, {}
for k = 0, 90 do
  fx[#fx + 1] = k
  local a, b = F.law(fit, k)
  fpar[#fpar + 1], fperp[#fperp + 1] = a, b
end
local px, ppar = X.xy(rows, "psi_deg", "f_par_N_m")
local _, pperp = X.xy(rows, "psi_deg", "f_perp_N_m")
X.plot{file = o.out .. "/rft_calibrate.png",
       series = {{x = px, y = ppar, label = "F_par measured", with = "points"},
                 {x = px, y = pperp, label = "F_perp measured", with = "points"},
                 {x = fx, y = fpar, label = "F_par fit", with = "lines"},
                 {x = fx, y = fperp, label = "F_perp fit", with = "lines"}},
       title = "Rod drag (" .. source .. (o.full and "" or ", reduced") .. ") and the fitted RFT law",
       xlabel = "psi (deg): angle between velocity and rod axis", ylabel = "force per unit length (N/m)"}

print()
X.print_table(columns, rows)
print()
print(string.format("fit (Maladen et al. 2009 form): C_S = %.5g N/m, C_F = %.5g N/m, C_L = %.5g N/m, gamma = %.5g, "
                    .. "rms = %.3g N/m (%d angles)", fit.C_S, fit.C_F, fit.C_L, fit.gamma, fit.rms, fit.n))
if zeta then print(string.format("3D RFT scale factor zeta = %.4g N/cm^3 (%s)", zeta, zeta_note)) end
print("wrote " .. medium_out)
