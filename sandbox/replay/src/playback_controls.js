// The time slider with play/pause and speed: the slider runs over the log's
// rows; playing advances the run's time by the wall time times the speed.

export class PlaybackControls {
  constructor(elements, log, onIndex) {
    this.el = elements;
    this.log = log;
    this.onIndex = onIndex;
    this.index = 0;
    this.playing = false;
    this.el.slider.min = '0';
    this.el.slider.max = String(log.rows - 1);
    this.el.slider.step = '1';
    this.el.slider.value = '0';
    this.el.slider.addEventListener('input', () => this.seekIndex(Number(this.el.slider.value)));
    this.el.play.addEventListener('click', () => this.toggle());
    document.addEventListener('keydown', (e) => {
      if (e.code === 'Space' && e.target === document.body) {
        e.preventDefault();
        this.toggle();
      }
    });
  }

  get speed() {
    return Number(this.el.speed.value) || 1;
  }

  get time() {
    return this.log.time[this.index];
  }

  seekIndex(index) {
    this.index = Math.min(Math.max(Math.round(index), 0), this.log.rows - 1);
    this.el.slider.value = String(this.index);
    this.el.time.textContent = `t = ${this.time.toFixed(3)} s / ${this.log.endTime.toFixed(3)} s`;
    this.onIndex(this.index);
  }

  seekTime(t) {
    this.seekIndex(this.log.indexAt(t));
  }

  toggle() {
    if (this.playing) this.pause();
    else this.play();
  }

  play() {
    if (this.index >= this.log.rows - 1) this.seekIndex(0);
    this.playing = true;
    this.el.play.textContent = 'pause';
    let simTime = this.time;
    let last = performance.now();
    const tick = (now) => {
      if (!this.playing) return;
      simTime += ((now - last) / 1000) * this.speed;
      last = now;
      this.seekTime(simTime);
      if (simTime >= this.log.endTime) this.pause();
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }

  pause() {
    this.playing = false;
    this.el.play.textContent = 'play';
  }
}
