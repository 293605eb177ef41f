// Light/dark theme: follows prefers-color-scheme until the reader picks one with the toggle,
// which is remembered in localStorage. Figures that draw on canvas read colours from CSS
// variables through cssColor() and redraw on the "themechange" event dispatched on document.

const STORAGE_KEY = "fullcar-theme";
const darkQuery = typeof matchMedia === "function" ? matchMedia("(prefers-color-scheme: dark)") : null;

/** The stored choice: "light", "dark" or "auto". */
export function storedTheme() {
  try {
    const value = localStorage.getItem(STORAGE_KEY);
    return value === "light" || value === "dark" ? value : "auto";
  } catch {
    return "auto";
  }
}

/** The theme in effect: "light" or "dark". */
export function effectiveTheme() {
  const chosen = document.documentElement.dataset.theme;
  if (chosen === "light" || chosen === "dark") return chosen;
  return darkQuery?.matches ? "dark" : "light";
}

/** Apply a choice ("light" | "dark" | "auto"), remember it and notify the figures. */
export function setTheme(choice) {
  if (choice === "auto") delete document.documentElement.dataset.theme;
  else document.documentElement.dataset.theme = choice;
  try {
    if (choice === "auto") localStorage.removeItem(STORAGE_KEY);
    else localStorage.setItem(STORAGE_KEY, choice);
  } catch {
    // Storage may be unavailable (file://, privacy modes); the choice then lasts for this visit.
  }
  document.dispatchEvent(new CustomEvent("themechange", { detail: { theme: effectiveTheme() } }));
}

/** Apply the stored theme and follow system changes while on "auto". */
export function initTheme() {
  const choice = storedTheme();
  if (choice !== "auto") document.documentElement.dataset.theme = choice;
  darkQuery?.addEventListener?.("change", () => {
    if (!document.documentElement.dataset.theme) {
      document.dispatchEvent(new CustomEvent("themechange", { detail: { theme: effectiveTheme() } }));
    }
  });
}

/** The computed value of a CSS custom property on the root, e.g. cssColor("--group1"). */
export function cssColor(name, fallback = "#888") {
  const value = getComputedStyle(document.documentElement).getPropertyValue(name).trim();
  return value || fallback;
}
