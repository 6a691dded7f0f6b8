
function fmt(x) { return (Math.abs(x) < 5e-13) ? "0" : x.toPrecision(4); }
function table(re, im) {
  let rows = "";
  const order = [...re.keys()].filter(j => im[j] >= -1e-12).sort((a, b) => re[a] - re[b]);
  for (const j of order) {
    const s = re[j], w = Math.abs(im[j]), wn = Math.hypot(s, w);
    const half = Math.abs(s) > 1e-12 ? fmt(Math.LN2 / Math.abs(s)) + (s < 0 ? " (t_1/2)" : " (t_2x)") : "-";
    rows += `<tr><td>${fmt(s)}${w > 0 ? " &plusmn; " + fmt(w) + "j" : ""}</td>`
          + `<td>${w > 0 ? fmt(-s / wn) : "-"}</td><td>${w > 0 ? fmt(wn) : "-"}</td>`
          + `<td>${w > 0 ? fmt(2 * Math.PI / w) : "-"}</td><td>${half}</td></tr>`;
  }
  const all = re.map((r, j) => [r, im[j]]);
  return `<table class='sp-roots' data-roots='${JSON.stringify(all)}'><tr>`
       + "<th>root (1/s)</th><th>&zeta;</th><th>&omega;<sub>n</sub> (1/s)</th>"
       + "<th>T (s)</th><th>time to half/double (s)</th></tr>" + rows + "</table>";
}
