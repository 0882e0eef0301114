function res = tmdi_reference(varargin)
% TMDI_REFERENCE  Reference model of the TMDI: the mechanical network of Eq. 25 of the paper,
%   m u_m'' + c (u_m' - u_1') + k (u_m - u_1) - b (u_2'' - u_m'') = 0,           (Eq. 25)
% in absolute coordinates along the damper axis, plus the weight m g of the mass (g = gravity
% component along the axis) and an optional force f_ext on it, integrated by classical
% fixed-step RK4.  Runs unchanged in MATLAB and GNU Octave; the same model as
% stc_tmdi/reference.py (same operations in the same order).
%
%   res = tmdi_reference(t, u1, v1, a2, p)
%     t        uniform time grid (s), n values
%     u1, v1   displacement (m) and velocity (m/s) of terminal 1 (P) at the RK4 stage times
%              t(1), t(1)+dt/2, t(2), ..., t(n): 2n-1 values
%     a2       acceleration (m/s^2) of terminal 2 (T) at the same times
%     p        struct: m, b, k, c (kg, kg, N/m, N s/m); optional g (m/s^2) and f_ext (N),
%              scalars or 2n-1 samples; optional um0, vm0 (default: at rest on terminal 1)
%     res      struct: t, u_m, v_m, a_m, stroke (u_m - u_1), inerter_force = b (a_m - a_2),
%              the inerter's force on T (Eq. 24)
%
%   tmdi_reference(in_csv, out_csv)
%     reads in_csv: line 1 "m,b,k,c,um0,vm0", line 2 their values, line 3 "t,u1,v1,a2,g,f_ext",
%     then 2n-1 rows at the half-step times; writes out_csv: a line
%     "t,u_m,v_m,a_m,stroke,inerter_force" and n rows (%.17g, values round-trip exactly).

if nargin == 2 && ischar(varargin{1}) && ischar(varargin{2})
  [th, u1, v1, a2, p] = read_input(varargin{1});
  res = integrate(th(1:2:end), u1, v1, a2, p);
  write_output(varargin{2}, res);
  if nargout == 0
    clear res;
  end
elseif nargin == 5
  res = integrate(varargin{:});
else
  error('tmdi_reference:usage', ...
        'usage: res = tmdi_reference(t, u1, v1, a2, p) or tmdi_reference(in_csv, out_csv)');
end
end


function res = integrate(t, u1, v1, a2, p)
t = t(:); u1 = u1(:); v1 = v1(:); a2 = a2(:);
n = numel(t);
nh = 2 * n - 1;
if n < 2 || numel(u1) ~= nh || numel(v1) ~= nh || numel(a2) ~= nh
  error('tmdi_reference:size', 'u1, v1, a2 must hold 2*numel(t)-1 half-step samples');
end
m = p.m; b = p.b; k = p.k; c = p.c;
if m + b <= 0
  error('tmdi_reference:mass', 'm + b must be > 0');
end
g = field_or(p, 'g', 0.0, nh);
f = field_or(p, 'f_ext', 0.0, nh);
x = u1(1); v = v1(1);
if isfield(p, 'um0') && ~isempty(p.um0), x = p.um0; end
if isfield(p, 'vm0') && ~isempty(p.vm0), v = p.vm0; end

mb = m + b;
drive = (b * a2 + m * g + f) / mb;   % prescribed part of the mass acceleration, every stage time
cm = c / mb;
km = k / mb;
xs = zeros(n, 1); vs = zeros(n, 1);
xs(1) = x; vs(1) = v;
for i = 1:n-1
  h = t(i+1) - t(i);
  j = 2 * i - 1;                      % samples j, j+1, j+2 at t, t+h/2, t+h
  k1x = v;
  k1v = drive(j) - cm * (v - v1(j)) - km * (x - u1(j));
  xa = x + 0.5 * h * k1x;
  va = v + 0.5 * h * k1v;
  k2x = va;
  k2v = drive(j+1) - cm * (va - v1(j+1)) - km * (xa - u1(j+1));
  xa = x + 0.5 * h * k2x;
  va = v + 0.5 * h * k2v;
  k3x = va;
  k3v = drive(j+1) - cm * (va - v1(j+1)) - km * (xa - u1(j+1));
  xa = x + h * k3x;
  va = v + h * k3v;
  k4x = va;
  k4v = drive(j+2) - cm * (va - v1(j+2)) - km * (xa - u1(j+2));
  x = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
  v = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  xs(i+1) = x;
  vs(i+1) = v;
end
u1g = u1(1:2:end); v1g = v1(1:2:end); a2g = a2(1:2:end);
am = drive(1:2:end) - cm * (vs - v1g) - km * (xs - u1g);   % Eq. 25 at the grid times
res.t = t;
res.u_m = xs;
res.v_m = vs;
res.a_m = am;
res.stroke = xs - u1g;
res.inerter_force = b * (am - a2g);                         % Eq. 24
end


function y = field_or(p, name, default, nh)
if isfield(p, name) && ~isempty(p.(name))
  y = p.(name);
else
  y = default;
end
y = y(:);
if numel(y) == 1
  y = y * ones(nh, 1);
elseif numel(y) ~= nh
  error('tmdi_reference:size', '%s must be a scalar or hold 2*numel(t)-1 samples', name);
end
end


function [th, u1, v1, a2, p] = read_input(path)
fid = fopen(path, 'r');
if fid < 0
  error('tmdi_reference:file', 'cannot open %s', path);
end
fgetl(fid);                                   % m,b,k,c,um0,vm0
vals = sscanf(fgetl(fid), '%f,');
fgetl(fid);                                   % t,u1,v1,a2,g,f_ext
data = fscanf(fid, '%f,%f,%f,%f,%f,%f', [6, Inf]);
fclose(fid);
if numel(vals) ~= 6 || size(data, 1) ~= 6 || mod(size(data, 2), 2) ~= 1
  error('tmdi_reference:file', '%s: not a tmdi_reference input file', path);
end
p.m = vals(1); p.b = vals(2); p.k = vals(3); p.c = vals(4);
p.um0 = vals(5); p.vm0 = vals(6);
data = data.';
th = data(:, 1); u1 = data(:, 2); v1 = data(:, 3); a2 = data(:, 4);
p.g = data(:, 5); p.f_ext = data(:, 6);
end


function write_output(path, res)
fid = fopen(path, 'w');
if fid < 0
  error('tmdi_reference:file', 'cannot write %s', path);
end
fprintf(fid, 't,u_m,v_m,a_m,stroke,inerter_force\n');
fprintf(fid, '%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n', ...
        [res.t, res.u_m, res.v_m, res.a_m, res.stroke, res.inerter_force].');
fclose(fid);
end
