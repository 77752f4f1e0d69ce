-- A __len metamethod makes a list claim 10^15 (or a negative number of)
-- elements: check_number_list reserved that much memory up front (bad_alloc,
-- an ASan or libFuzzer out-of-memory report), and sweep sized a vector with
-- a negative length (std::length_error through Lua). Each must be a clean
-- Lua error; the script ends normally (exit 0) when they are.
local function refused(pattern, f, ...)
  local ok, err = pcall(f, ...)
  assert(not ok and type(err) == "string" and err:find(pattern, 1, true),
         "expected an error with '" .. pattern .. "', got " .. tostring(ok) .. " " .. tostring(err))
end
local huge = setmetatable({1, 2}, {__len = function() return 1000000000000000 end})
refused("is a nil, not a number", scincus.fit_line, huge, huge)
local neg = setmetatable({}, {__len = function() return -5 end})
local s = scincus.load("tiny.yaml")
refused("the list of sets has -5 entries", scincus.sweep, s, neg, {in_process = true})
refused("the list of sets has 1000000000000000 entries", scincus.sweep, s, huge, {in_process = true})
