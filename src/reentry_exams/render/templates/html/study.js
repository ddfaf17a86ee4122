// reentry-exams: "Try it first" hides a part's answers (its worked solution, its verdicts,
// its calculator) until "Check this part". The page keeps nothing and sends nothing: a
// reload shows every part again. Without this script there is no control and nothing hidden.
"use strict";
document.documentElement.classList.add("js");

for (const answers of document.querySelectorAll(".answers[data-study]")) {
  const part = answers.dataset.study;
  const control = document.createElement("p");
  control.className = "study-control";
  const button = document.createElement("button");
  button.type = "button";
  button.setAttribute("aria-controls", answers.id);
  const said = document.createElement("span");
  const which = document.createElement("span");
  which.className = "sr";
  which.textContent = `: part ${part}`;
  button.append(said, which);
  const state = document.createElement("span");
  state.className = "study-state";
  state.setAttribute("aria-live", "polite");
  control.append(button, " ", state);
  answers.before(control);

  const show = (shown) => {
    answers.hidden = !shown;
    button.setAttribute("aria-expanded", String(shown));
    said.textContent = shown ? "Try it first" : "Check this part";
    state.textContent = shown ? "" : `The answers of ${part} are hidden: work it, then check.`;
  };
  button.addEventListener("click", () => show(answers.hidden));
  show(true);
}

// A link to a verdict inside a hidden part (the errata list, "What's wrong") shows that part.
const reveal = () => {
  const target = location.hash && document.getElementById(decodeURIComponent(location.hash.slice(1)));
  const hidden = target && target.closest(".answers[hidden]");
  if (hidden) {
    hidden.previousElementSibling.querySelector("button").click();
    target.scrollIntoView();
  }
};
addEventListener("hashchange", reveal);
reveal();
