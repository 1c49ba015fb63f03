// Placeholder page until the browser app lands: shows the CLI's particulars for the default scenario.
import { prepareScenario } from './physics/run.ts';

const app = document.getElementById('app');
const r = prepareScenario({});
if (app) app.textContent = r.ok ? `Seakeep: default barge, draft ${r.value.built.particulars.draft.toFixed(2)} m` : 'invalid default scenario';
