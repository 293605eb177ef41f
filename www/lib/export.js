/** Placeholder: figure exports are set up here. */
export function setupExports() {}
