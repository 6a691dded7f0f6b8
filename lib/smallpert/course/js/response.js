
const v = slider.value;
let best = 0;
for (let i = 1; i < x.length; i++) if (Math.abs(x[i] - v) < Math.abs(x[best] - v)) best = i;
const data = {t: src.data.t};
for (let o = 0; o < n_out; o++) data["y" + o] = Array.from(ys.slice((best * n_out + o) * nt, (best * n_out + o + 1) * nt));
src.data = data;
src.tags = [x[best]];
title.text = `free response at the nearest precomputed grid point, ${label} = ${x[best].toPrecision(4)}`;
