
const [a, b, c, d] = sliders.map(s => s.value);
const tr = a + d, det = a * d - b * c, s = tr / 2, q2 = s * s - det;
const q = Math.sqrt(Math.abs(q2));
const re = q2 >= 0 ? [s - q, s + q] : [s, s], im = q2 >= 0 ? [0, 0] : [-q, q];
const t = [], x1 = [], x2 = [];
for (let i = 0; i <= 200; i++) {
  const ti = tmax * i / 200;
  let C, S;   // e^{At} = e^{st} [C I + S (A - sI)]
  if (q2 > 1e-14) { C = Math.cosh(q * ti); S = Math.sinh(q * ti) / q; }
  else if (q2 < -1e-14) { C = Math.cos(q * ti); S = Math.sin(q * ti) / q; }
  else { C = 1; S = ti; }
  const e = Math.exp(s * ti);
  t.push(ti);
  x1.push(e * (C * x0[0] + S * ((a - s) * x0[0] + b * x0[1])));
  x2.push(e * (C * x0[1] + S * (c * x0[0] + (d - s) * x0[1])));
}
resp.data = {t: t, x1: x1, x2: x2};
now.data = {re: re, im: im};
let vecs = "";
if (q2 >= 0) {
  const xs = [], ys = [];
  for (const lam of re) {   // (A - lam I) v = 0
    let v = Math.abs(b) + Math.abs(lam - a) > Math.abs(c) + Math.abs(lam - d) ? [b, lam - a] : [lam - d, c];
    const m = Math.hypot(v[0], v[1]) || 1;
    v = [v[0] / m, v[1] / m];
    xs.push([-3 * v[0], 3 * v[0]]); ys.push([-3 * v[1], 3 * v[1]]);
    vecs += `<tr data-lambda="${lam}" data-v="${v[0]},${v[1]}"><td>${fmt(lam)}</td><td>(${fmt(v[0])}, ${fmt(v[1])})</td></tr>`;
  }
  eig.data = {xs: xs, ys: ys};
} else {
  eig.data = {xs: [], ys: []};
  vecs = "<tr><td colspan='2'>complex pair: the eigenvectors are complex, the motion spirals</td></tr>";
}
const kind = q2 < 0 ? (s < 0 ? "stable focus" : s > 0 ? "unstable focus" : "centre")
           : det < 0 ? "saddle (unstable)" : (s < 0 ? "stable node" : "unstable node");
div.text = `<b>tr A = ${fmt(tr)}, det A = ${fmt(det)}: ${kind}</b>` + table(re, im)
         + "<table class='sp-vectors'><tr><th>real eigenvalue</th><th>unit eigenvector</th></tr>" + vecs + "</table>";
