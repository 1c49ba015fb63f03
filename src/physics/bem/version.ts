/** The solver's name and version, in every file it writes (and in the page's cache keys). */
export const SEAKEEP_BEM_VERSION = 'Seakeep BEM 1.1';
