// Helpers of the export view. Pure.

// The file name of a Content-Disposition header ('attachment; filename="x.csv"'), or fallback.
export function dispositionName(header, fallback) {
  const m = /filename\*?=(?:UTF-8'')?"?([^";]+)"?/i.exec(header ?? '');
  return m ? decodeURIComponent(m[1]) : fallback;
}

export const FORMATS = {
  json: { label: 'JSON', accept: 'application/json', ext: 'json' },
  csv: { label: 'CSV (one row per day)', accept: 'text/csv', ext: 'csv' },
  fhir: { label: 'FHIR R4 Bundle', accept: 'application/fhir+json', ext: 'fhir.json' },
};

// Checks a date range typed by a person: '' when fine, else why not.
export function rangeProblem(from, to, today) {
  if (!from || !to) return 'Choose both dates.';
  if (from > to) return 'The first date is after the last.';
  if (to > today) return 'The last date is in the future.';
  return '';
}
