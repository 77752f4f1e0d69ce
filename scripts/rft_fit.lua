-- The in-plane RFT law and its fit to drag data (used by rft_calibrate.lua).
--
-- Law (Maladen, Ding, Li & Goldman, Science 2009, supplementary text; the
-- form plugins/contact/rft implements), per unit length, psi in [0, 90] deg
-- between the element's velocity and its axis:
--   F_perp(psi) = C_S sin(beta0) + C_F sin(psi),  tan(beta0) = gamma sin(psi)
--   F_par(psi)  = C_F cos(psi) + C_L (1 - sin(psi))
-- For a fixed gamma the law is linear in (C_S, C_F, C_L): the fit solves that
-- least-squares problem exactly for each gamma and minimises the residual over
-- gamma (a log-spaced scan, then golden-section refinement).
local M = {}

local function sin_beta0(gamma, psi)
  local tb = gamma * math.sin(psi)
  return tb / math.sqrt(1 + tb * tb)
end

function M.law(c, psi_deg)
  local psi = math.rad(psi_deg)
  local par = c.C_F * math.cos(psi) + c.C_L * (1 - math.sin(psi))
  local perp = c.C_S * sin_beta0(c.gamma, psi) + c.C_F * math.sin(psi)
  return par, perp
end

-- Solves the 3x3 system A x = b (Gaussian elimination, partial pivoting);
-- nil when singular.
local function solve3(A, b)
  local m = {}
  for i = 1, 3 do m[i] = {A[i][1], A[i][2], A[i][3], b[i]} end
  for col = 1, 3 do
    local piv = col
    for r = col + 1, 3 do if math.abs(m[r][col]) > math.abs(m[piv][col]) then piv = r end end
    if math.abs(m[piv][col]) < 1e-300 then return nil end
    m[col], m[piv] = m[piv], m[col]
    for r = col + 1, 3 do
      local f = m[r][col] / m[col][col]
      for k = col, 4 do m[r][k] = m[r][k] - f * m[col][k] end
    end
  end
  local x = {}
  for i = 3, 1, -1 do
    local s = m[i][4]
    for k = i + 1, 3 do s = s - m[i][k] * x[k] end
    x[i] = s / m[i][i]
  end
  return x
end

-- Least squares for (C_S, C_F, C_L) at a given gamma; returns the
-- coefficients and the sum of squared residuals (both components, equally
-- weighted; `w_par`, `w_perp` optional per-point weights).
local function linear_fit(data, gamma)
  local AtA = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}
  local Atb = {0, 0, 0}
  local rows = {}
  for i = 1, #data.psi_deg do
    local psi = math.rad(data.psi_deg[i])
    -- unknowns: C_S, C_F, C_L
    rows[#rows + 1] = {{0, math.cos(psi), 1 - math.sin(psi)}, data.f_par[i]}
    rows[#rows + 1] = {{sin_beta0(gamma, psi), math.sin(psi), 0}, data.f_perp[i]}
  end
  for _, r in ipairs(rows) do
    local a, y = r[1], r[2]
    for i = 1, 3 do
      Atb[i] = Atb[i] + a[i] * y
      for j = 1, 3 do AtA[i][j] = AtA[i][j] + a[i] * a[j] end
    end
  end
  local x = solve3(AtA, Atb)
  if not x then return nil, math.huge end
  local ss = 0
  for _, r in ipairs(rows) do
    local a, y = r[1], r[2]
    local e = a[1] * x[1] + a[2] * x[2] + a[3] * x[3] - y
    ss = ss + e * e
  end
  return {C_S = x[1], C_F = x[2], C_L = x[3], gamma = gamma}, ss
end

-- data = {psi_deg = {...}, f_par = {...}, f_perp = {...}} (N/m).
-- Returns {C_S, C_F, C_L, gamma, rms, n} (rms in N/m over both components).
function M.fit(data)
  local n = #data.psi_deg
  if n < 2 or #data.f_par ~= n or #data.f_perp ~= n then
    error("rft_fit: need at least two angles with both force components", 2)
  end
  local lo, hi = math.log(1e-2), math.log(1e3)
  local best, best_ss, best_k = nil, math.huge, 0
  local steps = 400
  for k = 0, steps do
    local g = math.exp(lo + (hi - lo) * k / steps)
    local c, ss = linear_fit(data, g)
    if c and ss < best_ss then best, best_ss, best_k = c, ss, k end
  end
  if not best then error("rft_fit: the drag data do not determine the law (singular least squares)", 2) end
  -- Golden section on log(gamma) around the best grid point.
  local a = lo + (hi - lo) * math.max(0, best_k - 1) / steps
  local b = lo + (hi - lo) * math.min(steps, best_k + 1) / steps
  local phi = (math.sqrt(5) - 1) / 2
  local function f(x)
    local _, ss = linear_fit(data, math.exp(x))
    return ss
  end
  local x1, x2 = b - phi * (b - a), a + phi * (b - a)
  local f1, f2 = f(x1), f(x2)
  for _ = 1, 80 do
    if f1 < f2 then b, x2, f2 = x2, x1, f1; x1 = b - phi * (b - a); f1 = f(x1)
    else a, x1, f1 = x1, x2, f2; x2 = a + phi * (b - a); f2 = f(x2) end
  end
  local g = math.exp(0.5 * (a + b))
  local c, ss = linear_fit(data, g)
  if c and ss < best_ss then best, best_ss = c, ss end
  best.rms = math.sqrt(best_ss / (2 * n))
  best.n = n
  return best
end

local function num(x) return string.format("%.6g", x) end

local function list(values)
  local parts = {}
  for i, v in ipairs(values) do parts[i] = num(v) end
  return "[" .. table.concat(parts, ", ") .. "]"
end

-- Writes a medium file (format: plugins/contact/rft/README.md).
-- m = {name=, description=, plane = {C_S=, C_F=, C_L=, gamma=, reference_depth_m=, source=},
--      surface = {zeta=, source=}, measured = {psi_deg=, f_par=, f_perp=}, comments = {lines}}
function M.write_medium(path, m)
  local out = {}
  out[#out + 1] = "# RFT medium file (format: plugins/contact/rft/README.md)."
  for _, line in ipairs(m.comments or {}) do out[#out + 1] = "# " .. line end
  out[#out + 1] = "format: scincus-rft-medium-1"
  out[#out + 1] = "name: " .. (m.name or "medium")
  out[#out + 1] = string.format("description: %q", m.description or "")
  if m.plane then
    local p = m.plane
    out[#out + 1] = "plane:"
    out[#out + 1] = "  form: maladen2009"
    out[#out + 1] = "  C_S_N_m: " .. num(p.C_S)
    out[#out + 1] = "  C_F_N_m: " .. num(p.C_F)
    out[#out + 1] = "  C_L_N_m: " .. num(p.C_L)
    out[#out + 1] = "  gamma: " .. num(p.gamma)
    if p.reference_depth_m then out[#out + 1] = "  reference_depth_m: " .. num(p.reference_depth_m) end
    if p.rms then out[#out + 1] = "  fit_rms_N_m: " .. num(p.rms) end
    out[#out + 1] = string.format("  source: %q", p.source or "")
  end
  if m.surface then
    out[#out + 1] = "surface:"
    out[#out + 1] = "  zeta: " .. num(m.surface.zeta)
    out[#out + 1] = string.format("  source: %q", m.surface.source or "")
  end
  if m.caps then
    out[#out + 1] = "caps:"
    out[#out + 1] = "  psi_deg: " .. list(m.caps.psi_deg)
    out[#out + 1] = "  leading_f_par_N_m: " .. list(m.caps.leading_f_par)
    out[#out + 1] = "  trailing_f_par_N_m: " .. list(m.caps.trailing_f_par)
    out[#out + 1] = "  f_perp_N_m: " .. list(m.caps.f_perp)
    out[#out + 1] = string.format("  source: %q", m.caps.source or "")
  end
  if m.measured then
    out[#out + 1] = "measured:"
    out[#out + 1] = "  psi_deg: " .. list(m.measured.psi_deg)
    out[#out + 1] = "  f_par_N_m: " .. list(m.measured.f_par)
    out[#out + 1] = "  f_perp_N_m: " .. list(m.measured.f_perp)
  end
  local f, err = io.open(path, "w")
  if not f then error("cannot write " .. path .. ": " .. tostring(err), 2) end
  f:write(table.concat(out, "\n") .. "\n")
  f:close()
end

return M
