
const v = slider.value, x = grid.data.x, n = nroots, N = x.length;
let k = 0;
while (k < N - 2 && x[k + 1] <= v) k++;
const t = Math.min(1, Math.max(0, (v - x[k]) / (x[k + 1] - x[k])));
const re = [], im = [];
for (let j = 0; j < n; j++) {
  re.push((1 - t) * grid.data["re" + j][k] + t * grid.data["re" + j][k + 1]);
  im.push((1 - t) * grid.data["im" + j][k] + t * grid.data["im" + j][k + 1]);
}
now.data = {re: re, im: im};
cursor.location = v;
const kk = t < 0.5 ? k : k + 1;
const lev = levels.length ? `<p class='sp-level'>at the nearest grid point, ${label} = ${x[kk].toPrecision(4)}: ${levels[kk]}</p>` : "";
div.text = `<b>${label} = ${v.toPrecision(4)}</b> (roots interpolated on the grid, error &le; ${err})`
         + table(re, im) + lev + note;
