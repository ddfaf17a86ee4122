// The calculators of the page, after EXAM and FORMULAS. A field is read on its own: one
// that holds no number is marked (aria-invalid and a message), and only the results that
// need it wait for it. A field the document ties to another is set from it.
const INPUTS = new Map(EXAM.inputs);
const TIES = new Map(EXAM.ties);
const NUMBERS = new Map(EXAM.numbers.map((number) => [number.id, number]));
const NEEDS_FIELD = "needs a number in a field marked above";
// A decimal point or comma, an optional sign (the typographic minus too) and exponent.
const WRITTEN = /^[+\-\u2212]?(\d+([.,]\d*)?|[.,]\d+)(e[+\-\u2212]?\d+)?$/i;

function finite(x) {
  if (!Number.isFinite(x)) throw new RangeError("undefined for these values");
  return x;
}
function reading(text) {
  const written = text.trim();
  if (written === "") return [NaN, "a value is needed"];
  if (!WRITTEN.test(written)) return [NaN, "not a number"];
  return [Number(written.replace(",", ".").replace(/\u2212/g, "-")), null];
}
function fourDigits(x) {
  return String(Number(x.toPrecision(4)));
}
function change(value, document) {
  if (document === null || document === 0) return "";
  const percent = (100 * (value - document)) / Math.abs(document);
  const tenth = Math.abs(percent).toFixed(1);
  const sign = tenth === "0.0" ? "" : percent < 0 ? "\u2212" : "+";
  return `${sign}${tenth} %`;
}
function part(form, attribute, name) {
  return form.querySelector(`[${attribute}="${CSS.escape(name)}"]`);
}
function mark(form, field, problem) {
  const message = part(form, "data-for", field.name);
  if (message) message.textContent = problem === null ? "" : problem;
  if (problem === null) field.removeAttribute("aria-invalid");
  else field.setAttribute("aria-invalid", "true");
}
function read(form) {
  const v = new Map();
  for (const [name, input] of INPUTS) v.set(name, input.si === null ? NaN : input.si);
  const bad = new Set();
  for (const field of form.querySelectorAll("input[name]")) {
    const input = INPUTS.get(field.name);
    if (input === undefined || TIES.has(field.name)) continue;
    const [value, problem] = reading(field.value);
    mark(form, field, problem);
    if (problem === null) v.set(field.name, value * input.factor);
    else bad.add(field.name);
  }
  for (const [name, tie] of TIES) {
    if (bad.has(tie.leader)) {
      bad.add(name);
      continue;
    }
    const factor = INPUTS.get(name).factor;
    let shown = (tie.sign * v.get(tie.leader)) / factor;
    if (tie.decimals !== null) shown = Number(shown.toFixed(tie.decimals));
    v.set(name, shown * factor);
    const field = form.querySelector(`input[name="${CSS.escape(name)}"]`);
    if (field) {
      field.value =
        tie.decimals !== null ? shown.toFixed(tie.decimals) : String(Number(shown.toPrecision(12)));
    }
  }
  return [v, bad];
}
function compute(v, bad) {
  const n = new Map();
  EXAM.numbers.forEach((number, i) => {
    const values = [];
    let why = null;
    for (const [kind, what] of number.with) {
      if (kind === "input") {
        if (bad.has(what)) why = why ?? NEEDS_FIELD;
        values.push(v.get(what));
      } else if (kind === "number") {
        const earlier = n.get(what);
        if (earlier.why !== undefined) why = why ?? earlier.why;
        values.push(earlier.value);
      } else values.push(what === null ? NaN : what);
    }
    if (why !== null) n.set(number.id, { why });
    else {
      try {
        n.set(number.id, { value: finite(FORMULAS[i](...values)) });
      } catch (error) {
        n.set(number.id, { why: error.message, domain: true });
      }
    }
  });
  return n;
}
function update(form) {
  const [v, bad] = read(form);
  const n = compute(v, bad);
  const blamed = new Map();
  for (const output of form.querySelectorAll("output[data-number]")) {
    const id = output.dataset.number;
    const number = NUMBERS.get(id);
    const result = n.get(id);
    const why = part(form, "data-why", id);
    const changed = part(form, "data-change", id);
    output.closest("li")?.classList.toggle("unavailable", result.why !== undefined);
    if (result.why === undefined) {
      const value = result.value / number.unit;
      output.value = fourDigits(value);
      output.dataset.value = String(value);
      if (why) why.textContent = "";
      if (changed) changed.textContent = change(value, number.document);
      continue;
    }
    output.value = "\u2014";
    output.dataset.value = "";
    if (why) why.textContent = result.why;
    if (changed) changed.textContent = "";
    // a value outside a formula's domain: said at each field it needs that was changed
    if (result.domain) {
      for (const name of number.needs) {
        const field = form.querySelector(`input[name="${CSS.escape(name)}"]`);
        if (field && !blamed.has(name) && field.value !== field.defaultValue) {
          blamed.set(name, result.why);
        }
      }
    }
  }
  for (const [name, why] of blamed) {
    const field = form.querySelector(`input[name="${CSS.escape(name)}"]`);
    if (!bad.has(name)) mark(form, field, why);
  }
}
function reset(form) {
  for (const field of form.querySelectorAll("input[name]")) field.value = field.defaultValue;
  update(form);
}
for (const form of document.querySelectorAll("form.calculator")) {
  form.addEventListener("input", () => update(form));
  form.addEventListener("submit", (event) => event.preventDefault());
  form.addEventListener("reset", (event) => {
    event.preventDefault();
    reset(form);
  });
}
