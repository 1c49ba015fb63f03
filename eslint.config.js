import js from '@eslint/js';
import tseslint from 'typescript-eslint';
import globals from 'globals';

export default tseslint.config(
  { ignores: ['dist/**', 'build/**', 'node_modules/**', 'coverage/**', 'docs/validation/**', '.scratch/**'] },
  js.configs.recommended,
  ...tseslint.configs.recommended,
  {
    languageOptions: { globals: { ...globals.browser, ...globals.node } },
    rules: {
      '@typescript-eslint/no-unused-vars': ['error', { argsIgnorePattern: '^_', varsIgnorePattern: '^_' }],
    },
  },
  {
    // The physics core is pure and deterministic: it imports nothing from the layers above it,
    // nothing that renders, and uses no clock or global randomness.
    files: ['src/physics/**/*.ts'],
    languageOptions: { globals: {} },
    rules: {
      'no-restricted-imports': ['error', {
        patterns: [
          { group: ['three', 'three/*', 'lil-gui', 'uplot', 'node:*', 'fs', 'path', 'worker_threads'], message: 'src/physics is pure: no rendering, DOM or Node APIs.' },
          { group: ['**/view/**', '**/worker/**', '**/cli/**', '**/app/**'], message: 'Dependencies point inward: physics imports nothing above it.' },
        ],
      }],
      'no-restricted-globals': ['error', 'window', 'document', 'self', 'performance', 'setTimeout', 'setInterval', 'requestAnimationFrame', 'postMessage', 'process', 'Date', 'console'],
      'no-restricted-properties': ['error',
        { object: 'Math', property: 'random', message: 'Use the seeded PRNG in src/physics/math/random.ts.' },
        // Engines differ in the last bits of these (Node vs Chromium): use src/physics/math/detmath.ts.
        ...['sin', 'cos', 'tan', 'exp', 'log', 'pow', 'atan', 'atan2', 'tanh', 'sinh', 'cosh', 'asinh', 'acosh', 'atanh',
          'log1p', 'expm1', 'hypot', 'cbrt', 'log10', 'log2', 'asin', 'acos'].map((property) => ({
          object: 'Math', property, message: 'Not bit-identical across engines: import it from src/physics/math/detmath.ts.',
        })),
      ],
      'no-restricted-syntax': ['error',
        { selector: "BinaryExpression[operator='**']", message: 'x ** y is not bit-identical across engines: multiply, or use pow from detmath.ts.' },
        { selector: "AssignmentExpression[operator='**=']", message: 'x **= y is not bit-identical across engines: use pow from detmath.ts.' },
      ],
    },
  },
  {
    // detmath implements the functions the rule above forbids (and may reference Math for checks).
    files: ['src/physics/math/detmath.ts'],
    rules: { 'no-restricted-properties': 'off', 'no-restricted-syntax': 'off' },
  },
  {
    files: ['src/worker/**/*.ts'],
    rules: {
      'no-restricted-imports': ['error', { patterns: [{ group: ['three', 'three/*', 'lil-gui', 'uplot', '**/view/**', '**/cli/**'], message: 'The worker adapts physics only.' }] }],
    },
  },
);
