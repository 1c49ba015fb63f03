/** Waves: dispersion, spectra, the Sea, the box-barge closed forms, the wave-load model and the scenario spec. */
export * from './dispersion';
export * from './spectra';
export * from './sea';
export * from './boxBargeClosedForm';
export * from './waveLoads';
export * from './spec';
