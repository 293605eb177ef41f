// The glossary (written by the glossary work): setupGlossary({ root, embed }).
export function setupGlossary() {}
