// Script errors of the page: shown in a banner, kept for the inspection object.

export class ScriptErrors {
  constructor(banner) {
    this.banner = banner;
    this.messages = [];
    window.addEventListener('error', (e) => this.report(e.message || String(e.error)));
    window.addEventListener('unhandledrejection', (e) => this.report(String(e.reason)));
  }

  report(message) {
    this.messages.push(message);
    if (!this.banner) return;
    this.banner.hidden = false;
    this.banner.textContent = `replay error: ${this.messages.join(' | ')}`;
  }
}
