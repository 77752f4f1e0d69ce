-- Shared by the experiment scripts: command-line arguments, scene files,
-- sweeps that keep going past a failed run, tables on stdout.
--
-- Every experiment script takes:
--   --full              the study's full-size scenes (default: the _reduced ones)
--   --out DIR           where CSV, JSON, PNG and the runs go (default runs/<script>)
--   --jobs N            parallel runs (default: the core count)
--   --threads N         threads of each run (default: the cores shared among the jobs)
--   --set KEY=VALUE     applied to every run (repeatable), e.g. --set cycles=2
--   --values A,B,...    the swept values (each script says which quantity)
--   --scenes F1,F2,...  scene files instead of the defaults (a tiny variant for CI)
--   --quiet             no progress line
local M = {}

M.nan = 0 / 0

function M.split(text, sep)
  local out = {}
  for piece in string.gmatch(text, "[^" .. (sep or ",") .. "]+") do out[#out + 1] = piece end
  return out
end

-- A list of swept values, ascending: the tables and the plots' lines follow
-- the swept quantity whatever order the command line gave.
function M.numbers(text)
  local out = {}
  for _, piece in ipairs(M.split(text)) do
    local v = tonumber(piece)
    if not v then error("not a number: '" .. piece .. "' in '" .. text .. "'", 0) end
    out[#out + 1] = v
  end
  table.sort(out)
  return out
end

-- Parses scincus.args. `spec` = {name = "script", usage = "what --values means",
-- values = {defaults}, options = {name = "description"} (extra options with one value)}.
function M.parse(spec)
  local o = {full = false, sets = {}, values = spec.values, quiet = false, extra = {}}
  local a = scincus.args
  local i = 1
  local function value()
    i = i + 1
    if a[i] == nil then error(a[i - 1] .. " needs a value", 0) end
    return a[i]
  end
  while i <= #a do
    local k = a[i]
    if k == "--full" then
      o.full = true
    elseif k == "--out" then
      o.out = value()
    elseif k == "--jobs" then
      o.jobs = math.tointeger(tonumber(value()))
      if not o.jobs or o.jobs < 1 then error("--jobs needs a positive integer", 0) end
    elseif k == "--threads" then
      o.threads = math.tointeger(tonumber(value()))
      if not o.threads or o.threads < 1 then error("--threads needs a positive integer", 0) end
    elseif k == "--set" then
      local key, v = value():match("^([^=]+)=(.*)$")
      if not key then error("--set takes KEY=VALUE", 0) end
      o.sets[#o.sets + 1] = {key, v}
    elseif k == "--values" then
      o.values = M.numbers(value())
    elseif k == "--scenes" then
      o.scenes = M.split(value())
    elseif k == "--quiet" then
      o.quiet = true
    elseif k == "--help" or k == "-h" then
      print("usage: scincus script " .. spec.name .. ".lua [--full] [--out DIR] [--jobs N] [--threads N]"
            .. " [--set KEY=VALUE]... [--values A,B,...] [--scenes F1,F2,...] [--quiet]")
      print("  --values: " .. (spec.usage or "the swept values"))
      for name, doc in pairs(spec.options or {}) do print("  --" .. name .. ": " .. doc) end
      if os.exit then os.exit(0) end  -- (a sandbox has no os.exit)
      error("help printed", 0)
    elseif spec.options and k:sub(1, 2) == "--" and spec.options[k:sub(3)] then
      o.extra[k:sub(3)] = value()
    else
      error("unknown argument '" .. k .. "' (try --help)", 0)
    end
    i = i + 1
  end
  if o.out == nil then
    o.out = (scincus.sandbox and scincus.out_dir or "runs") .. "/" .. spec.name
  end
  scincus.mkdir(o.out)
  return o
end

-- scenes/<base>_reduced.yaml, or scenes/<base>.yaml with --full.
function M.scene_file(base, full)
  return scincus.script_dir .. "/../scenes/" .. base .. (full and "" or "_reduced") .. ".yaml"
end

-- The scenes to use: the defaults {{label=, file=}, ...} or --scenes in order
-- (labelled like the defaults they replace).
function M.scenes(o, defaults)
  if not o.scenes then return defaults end
  local out = {}
  for k, file in ipairs(o.scenes) do
    out[k] = {label = defaults[k] and defaults[k].label or file:match("([^/]+)%.ya?ml$") or file, file = file}
  end
  return out
end

-- What a plot title says about the scene size: nothing for --scenes files.
function M.size_note(o, reduced)
  if o.scenes then return "" end
  return o.full and " (full size)" or (reduced or " (reduced scene)")
end

-- Loads a scene and applies every --set.
function M.load(file, o)
  local s = scincus.load(file)
  for _, kv in ipairs(o.sets) do s:set(kv[1], kv[2]) end
  return s
end

-- A sweep that reports failed runs and carries on (their values are NaN).
function M.sweep(scene, sets, o, subdir, keep_series)
  local rs = scincus.sweep(scene, sets, {jobs = o.jobs, threads = o.threads, out = o.out .. "/" .. subdir,
                                         check = false, quiet = o.quiet, series = keep_series or false})
  for i, r in ipairs(rs) do
    if r.status ~= "ok" then
      local what = {}
      for k, v in pairs(sets[i]) do what[#what + 1] = k .. "=" .. tostring(v) end
      io.stderr:write(string.format("warning: %s run %d (%s) %s: %s\n", subdir, i, table.concat(what, ", "),
                                    r.status, r.error or "?"))
      -- What a failed run measured up to its failure is not a result: kept
      -- aside (r.partial_summary) so that tables and plots show NaN.
      r.partial_summary, r.summary, r.series = r.summary, {}, nil
    end
  end
  return rs
end

-- A summary value as a number (NaN when absent, null or not a number).
function M.num(summary, key)
  local v = summary and summary[key]
  if type(v) == "number" then return v end
  return M.nan
end

function M.finite(v) return type(v) == "number" and v == v and v ~= math.huge and v ~= -math.huge end

-- Fit of y against x over the finite points; nil when fewer than two.
function M.fit(x, y)
  local fx, fy = {}, {}
  for i = 1, #x do
    if M.finite(x[i]) and M.finite(y[i]) then fx[#fx + 1] = x[i]; fy[#fy + 1] = y[i] end
  end
  if #fx < 2 then return nil end
  local ok, slope, intercept, se, se_intercept, r2 = pcall(scincus.fit_line, fx, fy)
  if not ok then return nil end
  return {slope = slope, intercept = intercept, slope_se = se, intercept_se = se_intercept, r2 = r2, n = #fx}
end

local function cell(v)
  if type(v) == "number" then
    if v ~= v then return "nan" end
    if math.type(v) == "integer" then return tostring(v) end
    return string.format("%.4g", v)
  end
  return tostring(v)
end

-- Prints rows (tables keyed by column) as an aligned table.
function M.print_table(columns, rows)
  local width = {}
  for c, name in ipairs(columns) do width[c] = #name end
  local text = {}
  for r, row in ipairs(rows) do
    text[r] = {}
    for c, name in ipairs(columns) do
      text[r][c] = cell(row[name])
      width[c] = math.max(width[c], #text[r][c])
    end
  end
  local function line(values)
    local parts = {}
    for c, v in ipairs(values) do parts[c] = string.rep(" ", width[c] - #v) .. v end
    print(table.concat(parts, "  "))
  end
  line(columns)
  for r = 1, #rows do line(text[r]) end
end

-- Points of `rows` where row[key] == value, as x/y lists.
function M.xy(rows, xkey, ykey, filter_key, filter_value)
  local x, y = {}, {}
  for _, row in ipairs(rows) do
    if filter_key == nil or row[filter_key] == filter_value then
      x[#x + 1] = row[xkey]
      y[#y + 1] = row[ykey]
    end
  end
  return x, y
end

-- A fitted line over [x0, x1] for plotting.
function M.fit_series(fit, x0, x1, label)
  return {x = {x0, x1}, y = {fit.intercept + fit.slope * x0, fit.intercept + fit.slope * x1}, label = label,
          with = "lines"}
end

function M.range(values)
  local lo, hi = math.huge, -math.huge
  for _, v in ipairs(values) do
    if M.finite(v) then lo = math.min(lo, v); hi = math.max(hi, v) end
  end
  return lo, hi
end

-- Only the series with at least one finite point (gnuplot refuses empty data).
function M.plottable(series)
  local out = {}
  for _, s in ipairs(series) do
    local any = false
    for i = 1, #s.y do any = any or (M.finite(s.x[i]) and M.finite(s.y[i])) end
    if any then out[#out + 1] = s end
  end
  return out
end

function M.plot(args)
  args.series = M.plottable(args.series)
  if #args.series == 0 then
    io.stderr:write("warning: nothing to plot for " .. args.file .. " (every run failed)\n")
    return
  end
  scincus.plot(args)
  print("wrote " .. args.file)
end

return M
