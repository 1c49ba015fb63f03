// The browser app: physics in a Web Worker, three.js scene, lil-gui panel, uPlot time series.
// lil-gui's package exports only its JS; its stylesheet is imported by path so that no inline <style> is needed (CSP).
import '../node_modules/lil-gui/dist/lil-gui.min.css';
import 'uplot/dist/uPlot.min.css';
import './view/style.css';
import { App } from './view/app.ts';
import { restoreUploadedHull } from './view/hullPanel.ts';

// A hull uploaded in an earlier visit is registered first (only then: it is read from IndexedDB).
void restoreUploadedHull().finally(() => new App());
