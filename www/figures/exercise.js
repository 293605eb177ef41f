// The exercise panel (shown when the address carries ?exercise=): the exercise's car (a student's
// own when the exercise draws it from a student id), its questions with an answer field each, and
// for each a check, feedback that names the classic slips (another unit, a factor 2π, the sign),
// hints that open the derivation step or panel behind it, and the worked solution on request or
// after the exercise's number of tries. Every answer is computed with the solver when the student
// checks (lib/exercise.js answerOf), for the exercise's car, whatever the student has changed since;
// nothing of an answer is in the page before that. Inside an LMS the score goes to it (lib/scorm.js).
import { el, clear } from "../lib/dom.js";
import { symbol, formatNumber } from "../lib/format.js";
import { KINDS, questionText, unitOf, answerOf, checkNumber, checkExpression, probeCars, scoreOf, exerciseCar, hashText } from "../lib/exercise.js";
import { connectScorm } from "../lib/scorm.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "exercise";
export const title = "Exercise";
export const needs = [];

/** What each kind's hint says; the button beside it opens the step or panel named in KINDS. */
const HINTS = {
  frequency: "Split the equations into their groups, then solve det(K − ω²M) = 0 for the group's ω² (eq. 20). Remember f = ω/2π.",
  dominant: "Find the mode's shape φ and compare the kinetic-energy shares mᵢφᵢ² of the coordinates.",
  matrix: "Write the energies in the coordinates and differentiate (Lagrange's equation); an entry is the coefficient that ties the row's equation to the column's coordinate.",
  criticalSpeed: "A road of wavelength L at speed V shakes the car at f = V/L (eq. 21). Which natural frequency belongs to the mode?",
  amplitudeRatio: "Solve (K − ω²M + iωC) X = (Ky + iωCy) Y at the given ω, then divide the amplitude by ym (eq. 24).",
  transient: "Run the case in the transient panel and read the measure from its ride table.",
  ride: "The ride panel integrates the response PSD over the band; read the RMS value there.",
};

/** Where a hint leads, by the panel it opens. */
const HINT_TARGET = { derivation: "Open the derivation step", road: "Open the road-speed panel", frf: "Open the frequency response", transient: "Open the transient panel", ride: "Open the ride panel" };

/** A refusal in words: the solver's structured Error as a sentence, anything else by its message. */
function refusalWords(error) {
  return error?.field ? solverRefusal(error) : String(error?.message ?? error);
}

/**
 * The attempts at an exercise, one per student: kept for the browser session (typing the same id
 * again or reloading continues one) and in the LMS. `states` is the attempt in use, one per question.
 */
function attemptStore(spec, scorm) {
  const states = spec.questions.map(() => ({ right: false, revealed: false, revealedFirst: false, tries: 0 }));
  // Each attempt (this exercise, this student) is kept for the browser session: typing the same id
  // again or reloading the page continues it, so a shown solution stays shown and counted.
  const exerciseKey = hashText(JSON.stringify(spec)).toString(36);
  const attemptKey = (id) => `fullcar-attempt:${exerciseKey}:${id.trim().toLowerCase()}`;

  /** This student's attempt as it was left, or a fresh one. */
  function load(id) {
    let saved = null;
    try {
      saved = JSON.parse(sessionStorage.getItem(attemptKey(id)) ?? "null");
    } catch {
      saved = null; // no storage, or not ours: a fresh attempt
    }
    // The LMS keeps the attempt across sessions (cmi.suspend_data): a relaunch resumes it, even in
    // another browser. Only an attempt at this exercise by this student is taken.
    if (!saved && scorm.suspendData) {
      try {
        const kept = JSON.parse(scorm.suspendData);
        if (kept?.exercise === exerciseKey && String(kept.student ?? "").toLowerCase() === id.trim().toLowerCase()) saved = kept.states;
      } catch {
        // not ours: a fresh attempt
      }
    }
    states.forEach((state, i) => {
      const was = Array.isArray(saved) && saved.length === states.length ? saved[i] : {};
      Object.assign(state, { right: was?.right === true, revealed: was?.revealed === true, revealedFirst: was?.revealedFirst === true, tries: Number.isInteger(was?.tries) && was.tries >= 0 ? was.tries : 0 });
    });
  }

  function save(student, acted) {
    try {
      sessionStorage.setItem(attemptKey(student), JSON.stringify(states));
    } catch {
      // no storage (a sandboxed frame): the attempt lasts as long as the page
    }
    if (acted) scorm.suspend(JSON.stringify({ exercise: exerciseKey, student: student.trim(), states }));
  }
  return { states, load, save };
}

/** The student id typed earlier in this browser session for this exercise. */
function storedStudent(spec) {
  try {
    return sessionStorage.getItem(`fullcar-student:${spec.seed}`) ?? "";
  } catch {
    return "";
  }
}

/** The exercise's car, as a table of its parameters (the exercise's own marked), in `carBox`. */
function renderCar(carBox, params, { spec, model, student, drawn }) {
  clear(carBox);
  if (drawn && !student) {
    carBox.append(el("p", { class: "note" }, "Type your student id to get your car and the questions."));
    return;
  }
  const own = new Set([...Object.keys(spec.random), ...Object.keys(spec.params)]);
  // Only the parameters of this car's model: an extension's (a seat's ks, an anti-roll bar) only
  // when the car has it, or when the exercise sets it.
  const inPlay = (p) => own.has(p.name) || !p.inPlayWith || params[p.inPlayWith] !== 0;
  const table = el("table", { class: "data exercise-parameters" },
    el("caption", {}, drawn ? `The car for student ${student}` : "The car"),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Parameter"), el("th", { scope: "col" }, "Value"), el("th", { scope: "col" }, "Unit"), el("th", { scope: "col" }, "What"))),
    el("tbody", {}, model.parameters.filter(inPlay).map((p) => el("tr", { class: own.has(p.name) ? "exercise-own" : "", dataset: { parameter: p.name } },
      el("td", {}, symbol(p.latex)), el("td", { class: "value" }, formatNumber(params[p.name], 6)), el("td", {}, p.unit), el("td", {}, p.description)))));
  carBox.append(el("div", { class: "table-wrap" }, table));
}

/** A question's answer field: a choice of coordinate, or text (a number, or an expression). */
function answerField(question, index, model, itemId) {
  if (question.kind === "dominant") {
    return el("select", { "aria-labelledby": `${itemId}-prompt`, name: `answer-${index + 1}` },
      el("option", { value: "" }, "choose a coordinate"), model.dofs.map((d) => el("option", { value: d.name }, `${d.plain} ${d.description}`)));
  }
  return el("input", { type: "text", inputmode: question.form === "symbolic" ? "text" : "decimal", autocomplete: "off", spellcheck: "false", "aria-labelledby": `${itemId}-prompt`, name: `answer-${index + 1}`, class: question.form === "symbolic" ? "exercise-expression" : "" });
}

/** A question's hint: what to do, and a button that opens the step or panel behind it (at a cost, where that panel shows the answer). */
function hintBox(question, { spec, states, report, ctx }) {
  const hint = el("div", { class: "exercise-hint", hidden: true }, el("p", {}, HINTS[question.kind]));
  const target = KINDS[question.kind].hint;
  if (target?.panel) {
    // A panel the exercise hides that shows the answer itself is a solution seen: opening it from the
    // hint costs every unanswered question it answers (the hint says so), as showing the solution does.
    const costly = target.shows && !spec.panels.includes(target.panel);
    const open = el("button", { type: "button", class: "link-button" }, HINT_TARGET[target.panel] ?? `Open ${target.panel}`);
    open.addEventListener("click", () => {
      if (costly) {
        spec.questions.forEach((other, i) => {
          const where = KINDS[other.kind].hint;
          if (where?.panel === target.panel && where.shows && !states[i].right) states[i].revealedFirst = true;
        });
        report();
      }
      ctx.revealPanel(target.panel, target.step);
    });
    hint.append(open);
    if (costly) hint.append(el("p", { class: "note" }, "That panel shows the answer: a question it answers then scores nothing."));
  }
  return hint;
}

/**
 * One question: its prompt, answer field and check, the feedback, the hint and the worked solution.
 * page: { spec, model, states, ctx, answer(question), judge(question, input), report(), act() }.
 */
function questionItem(question, index, page) {
  const { spec, model, ctx, answer, judge, report } = page;
  const state = page.states[index];
  const itemId = `exercise-q${index + 1}`;
  const item = el("li", { class: "exercise-question", id: itemId, dataset: { kind: question.kind } });
  item.append(el("p", { class: "exercise-prompt", id: `${itemId}-prompt` }, questionText(question, model)));
  const feedback = el("p", { class: "exercise-feedback", role: "status", "aria-live": "polite" });
  const solution = el("div", { class: "exercise-solution", hidden: true });
  const tries = el("span", { class: "exercise-tries" });
  const field = answerField(question, index, model, itemId);
  const unit = unitOf(question);
  const check = el("button", { type: "button", class: "exercise-check" }, "Check");
  const form = el("div", { class: "exercise-answer" }, field, unit && unit !== "SI" ? el("span", { class: "unit" }, unit) : null, check, tries);
  const hint = hintBox(question, page);
  const hintButton = el("button", { type: "button", class: "exercise-hint-button", "aria-expanded": "false" }, "Hint");
  hintButton.addEventListener("click", () => {
    hint.hidden = !hint.hidden;
    hintButton.setAttribute("aria-expanded", String(!hint.hidden));
  });
  const solutionButton = spec.solution ? el("button", { type: "button", class: "exercise-solution-button" }, "Show the worked solution") : null;
  solutionButton?.addEventListener("click", () => {
    page.act();
    showSolution();
  });
  item.append(form, feedback, el("div", { class: "exercise-help" }, hintButton, solutionButton), hint, solution);

  function showSolution() {
    if (!state.right && !state.revealed) state.revealedFirst = true;
    state.revealed = true;
    let worked;
    try {
      worked = answer(question);
    } catch (error) {
      feedback.textContent = `The solver could not compute this question for the car. ${refusalWords(error)}`;
      return;
    }
    clear(solution);
    solution.append(el("h4", {}, "Worked solution"), el("ol", {}, worked.steps.map((line) => el("li", {}, line))),
      el("p", { class: "exercise-result" }, "Answer: ", answerText(worked, question, model)));
    solution.hidden = false;
    if (solutionButton) solutionButton.disabled = true;
    if (question.kind === "matrix" && question.form === "symbolic" && !worked.expression) {
      ctx.loadText().then((text) => {
        const symbolic = text.symbolicMatrices(ctx.params()).symbolic[question.matrix].text[worked.index[0]][worked.index[1]];
        solution.querySelector(".exercise-result").append(` = ${symbolic}`);
      }).catch(() => {});
    }
    report();
  }

  check.addEventListener("click", () => {
    page.act();
    let verdict;
    try {
      verdict = judge(question, field.value);
    } catch (error) {
      feedback.textContent = `The solver could not compute this question for the car. ${refusalWords(error)}`;
      feedback.dataset.verdict = "error";
      return;
    }
    if (verdict.verdict !== "invalid") state.tries += 1;
    if (verdict.verdict === "right") state.right = true;
    if (verdict.verdict !== "invalid") page.scorm.interaction({ id: `q${index + 1}`, response: field.value, correct: verdict.verdict === "right" });
    feedback.textContent = verdict.message;
    // Right after the answer was shown: say why the score does not move.
    if (verdict.verdict === "right" && state.revealedFirst) feedback.textContent += " It does not count toward your score, because the answer was shown to you (the worked solution, or a panel that gives it) before you gave it.";
    feedback.dataset.verdict = verdict.verdict;
    item.dataset.verdict = verdict.verdict;
    tries.textContent = state.tries ? `${state.tries} ${state.tries === 1 ? "try" : "tries"}` : "";
    if (!state.right && spec.tries > 0 && state.tries >= spec.tries && !state.revealed) {
      feedback.textContent += ` After ${spec.tries} tries, here is the worked solution.`;
      showSolution();
    }
    report();
  });
  field.addEventListener("keydown", (event) => {
    if (event.key === "Enter") check.click();
  });
  // A kept attempt shows where it was left.
  tries.textContent = state.tries ? `${state.tries} ${state.tries === 1 ? "try" : "tries"}` : "";
  if (state.right) {
    feedback.textContent = "Answered right earlier.";
    feedback.dataset.verdict = "right";
  }
  if (state.revealed) showSolution();
  return item;
}

/** Judge an answer with the solver, now (theCar(): the exercise's car for this student). */
function judge(question, input, { answer, theCar, model, solveWith }) {
  if (question.kind === "dominant") {
    if (!input) return { verdict: "invalid", message: "Choose a coordinate." };
    const { choice } = answer(question);
    return input === choice ? { verdict: "right", message: "Right." } : { verdict: "wrong", message: "Not that one: compare the energy shares of the coordinates in this mode." };
  }
  if (question.kind === "matrix" && question.form === "symbolic") {
    const params = theCar();
    const names = model.parameters.map((p) => p.name);
    const [i, j] = answer(question).index;
    return checkExpression(input, { names, cars: probeCars(params), entryAt: (car) => solveWith(car, (c) => c.systemMatrices()[question.matrix][i][j]) });
  }
  const { value } = answer(question);
  return checkNumber(input, value, { tol: question.tol, unit: unitOf(question) === "SI" ? "" : unitOf(question) });
}

/** The worked answer in words: the coordinate, or the number with its unit and expression. */
function answerText(worked, question, model) {
  if (question.kind === "dominant") {
    const dof = model.dof(worked.choice);
    return `${dof.plain}, the ${dof.description}`;
  }
  const unit = worked.unit && worked.unit !== "SI" ? ` ${worked.unit}` : "";
  return `${formatNumber(worked.value, 5)}${unit}${worked.expression ? ` = ${worked.expression}` : ""}`;
}

/** Mount the exercise panel. ctx.exercise holds the exercise; ctx.solveWith, ctx.setExerciseCar, ctx.revealPanel and ctx.loadText come from the page. */
export function mount(container, ctx) {
  const { model } = ctx;
  const spec = ctx.exercise;
  const root = el("div", { class: "exercise" });
  container.append(root);
  const scorm = connectScorm();
  let acted = false; // whether the student has checked an answer or asked for a solution on this page
  const drawn = Object.keys(spec.random).length > 0;
  // Inside an LMS that names the learner, the car is drawn from that id: there is none to type.
  const lmsStudent = scorm.connected ? scorm.studentId : "";
  let student = drawn ? lmsStudent || storedStudent(spec) : "";
  const attempt = attemptStore(spec, scorm);
  const { states } = attempt;
  attempt.load(student);

  root.append(el("h3", { class: "exercise-title" }, spec.title));
  if (spec.intro) root.append(el("p", { class: "exercise-intro" }, spec.intro));

  // The student id that picks this student's car.
  const idForm = el("form", { class: "exercise-student" });
  const idInput = el("input", { type: "text", name: "student", autocomplete: "off", spellcheck: "false", "aria-describedby": "exercise-student-note", value: student, maxlength: "60" });
  idForm.append(el("label", {}, "Your student id ", idInput), el("button", { type: "submit" }, "Get my car"),
    el("p", { class: "note", id: "exercise-student-note" }, "Each student id gives its own car, the same every time: type yours as your instructor asked."));
  idForm.addEventListener("submit", (event) => {
    event.preventDefault();
    const typed = idInput.value.trim();
    if (!typed) {
      idInput.focus();
      return;
    }
    if (typed.toLowerCase() !== student.trim().toLowerCase()) attempt.load(typed); // another student: their own attempt
    student = typed;
    try {
      sessionStorage.setItem(`fullcar-student:${spec.seed}`, student);
    } catch {
      // no storage (a sandboxed frame): the id lasts as long as the page
    }
    useCar();
    renderQuestions();
  });
  if (drawn && lmsStudent) root.append(el("p", { class: "note exercise-lms-student" }, `Your car is drawn from your id in the course, ${lmsStudent}.`));
  else if (drawn) root.append(idForm);

  const carBox = el("div", { class: "exercise-car" });
  const list = el("ol", { class: "exercise-questions" });
  const score = el("p", { class: "exercise-score", role: "status", "aria-live": "polite" });
  root.append(carBox, list, score);

  /** The exercise's car for this student, from the preset and the exercise's values. */
  function theCar() {
    return exerciseCar(spec, ctx.exercisePreset(), student);
  }

  function useCar() {
    const params = theCar();
    ctx.setExerciseCar(params);
    renderCar(carBox, params, { spec, model, student, drawn });
  }

  function report() {
    const result = scoreOf(states, spec.pass);
    score.textContent = `Score: ${result.right} of ${result.total} right (${result.score} %)${result.done ? ` — finished, ${result.status === "passed" ? "passed" : "not passed"}` : ""}.`;
    // The LMS hears of this attempt only once the student has done something in it (a check, a
    // solution asked for): opening the exercise again does not report a fresh 0.
    attempt.save(student, acted); // before the report, whose commit then keeps the attempt in the LMS too
    if (acted) scorm.report({ score: result.score, status: result.status });
  }

  /** The answer now, from the solver, for the exercise's car (never kept in the page). */
  function answer(question) {
    return answerOf(question, { params: theCar(), model, solve: ctx.solveWith });
  }

  const page = {
    spec, model, states, ctx, scorm, answer, report,
    judge: (question, input) => judge(question, input, { answer, theCar, model, solveWith: ctx.solveWith }),
    act: () => { acted = true; },
  };

  function renderQuestions() {
    clear(list);
    if (drawn && !student) {
      score.textContent = "";
      return;
    }
    spec.questions.forEach((question, index) => list.append(questionItem(question, index, page)));
    report();
  }

  const onLeave = () => scorm.finish();
  addEventListener("pagehide", onLeave);
  if (!drawn || student) useCar();
  else renderCar(carBox, null, { spec, model, student, drawn });
  renderQuestions();

  return {
    update() {},
    destroy() {
      removeEventListener("pagehide", onLeave);
      scorm.finish();
      root.remove();
    },
  };
}
